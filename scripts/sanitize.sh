#!/usr/bin/env bash
# The test suite under sanitizers:
#   address  build-asan/: everything built by clang-14 with -DISOEMP_SANITIZE=address,undefined
#            and -DISOEMP_FUZZ=ON (so that scripts/fuzz.sh can run the libFuzzer targets of
#            the same tree: ISOEMP_FUZZ_BUILD=build-asan), the whole ctest suite run with
#            halt_on_error=1 and leak checking on (the Python module is left out: Debian's
#            python3 is not instrumented, so an ASan module cannot load into it);
#   thread   build-tsan/: -DISOEMP_SANITIZE=thread, the threaded tests (worker pool, optimizer at
#            1/2/3 threads, the editor's search session, batch jobs side by side) under
#            ThreadSanitizer.
# scripts/sanitize.sh [address|thread|all] (default all). Suppressions in tests/sanitizers/
# cover dependencies only. Each stage prints its wall time.
set -euo pipefail
cd "$(dirname "$0")/.."
which="${1:-all}"
jobs="${ISOEMP_SANITIZE_JOBS:-$(nproc)}"
supp="$PWD/tests/sanitizers"

stage() {  # stage NAME COMMAND...: runs and reports the seconds it took
  local name="$1" start=$SECONDS
  shift
  "$@"
  echo "sanitize: $name took $((SECONDS - start)) s"
}

# -O1 with line tables and assertions on: the sanitizers' advice, and much quicker to compile
# than -O2 -g on Eigen-heavy code.
build_type=(-DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -g1"
            -DCMAKE_C_FLAGS_SANITIZE="-O1 -g1")

if [ "$which" = all ] || [ "$which" = address ]; then
  stage "asan configure" env CC=clang-14 CXX=clang++-14 cmake -S . -B build-asan "${build_type[@]}" \
    -DISOEMP_SANITIZE=address,undefined -DISOEMP_FUZZ=ON -DISOEMP_BUILD_PYTHON=OFF \
    ${ISOEMP_SANITIZE_CMAKE_ARGS:-} >/dev/null
  stage "asan build" cmake --build build-asan -j "$jobs"
  # allocator_may_return_null: a huge allocation a file asks for throws bad_alloc as without
  # ASan (the readers turn it into an Error), instead of ending the process.
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:allocator_may_return_null=1:strict_string_checks=1"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
  stage "asan ctest" ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 1500
  unset ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS
fi

if [ "$which" = all ] || [ "$which" = thread ]; then
  stage "tsan configure" cmake -S . -B build-tsan "${build_type[@]}" \
    -DISOEMP_SANITIZE=thread ${ISOEMP_SANITIZE_CMAKE_ARGS:-} >/dev/null
  stage "tsan build" cmake --build build-tsan -j "$jobs" --target optim_test editor_test batch_test
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
  # Not the letter's statistics over seeds (DefaultsBeat...): the same threaded loop as the
  # other optimizer tests, several times over, and most of this stage's time under TSan.
  stage "tsan ctest" ctest --test-dir build-tsan --output-on-failure -j "$jobs" --timeout 1500 \
    -R '^(WorkerPoolRace|IsoempOptimizer|OptimizationSession|BatchRunner)\.' \
    -E 'DefaultsBeatTheFixedExplorationsBestOnTheLetter'
  unset TSAN_OPTIONS
fi
