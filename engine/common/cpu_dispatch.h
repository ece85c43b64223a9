#pragma once

// ISOEMP_AVX2_CLONE before a hot function's definition: GCC and Clang also compile it for
// AVX2 and pick that copy at load time on a CPU that has it (the build itself targets plain
// x86-64). Vectors twice as wide, the same IEEE operations: the file that holds such a
// function is compiled with -ffp-contract=off (engine/CMakeLists.txt), so that neither copy
// fuses a multiply and an add, and both return the same bits. Not in sanitizer builds: the
// sanitizers instrument the resolver that picks the copy, which runs before their runtime is
// set up (TSan's test binaries crashed at start). GCC says so by __SANITIZE_*__, Clang 14
// only through __has_feature.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
#define ISOEMP_SANITIZED_BUILD 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define ISOEMP_SANITIZED_BUILD 1
#endif
#endif
#ifndef ISOEMP_AVX2_CLONE
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(__AVX2__) && \
    !defined(ISOEMP_SANITIZED_BUILD)
#define ISOEMP_AVX2_CLONE __attribute__((target_clones("avx2", "default")))
#else
#define ISOEMP_AVX2_CLONE
#endif
#endif
