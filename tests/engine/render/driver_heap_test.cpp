// A GL context keeps the heap the driver frees between frames (render/driver_heap.h).
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "render/gl_context.h"

namespace isoemp {
namespace {

#if defined(__GLIBC__) && !defined(ISOEMP_TEST_UNDER_SANITIZER)
// 4 MB in blocks of 64 KB (past glibc's small-block caches, below its mmap threshold, so they
// come from the top of the heap and fall back into it when freed), freed newest first.
// Returns how far the heap's end moved back when they were freed.
long heap_given_back() {
  std::vector<char*> blocks;
  blocks.reserve(64);
  for (int i = 0; i < 64; ++i) {
    blocks.push_back(static_cast<char*>(std::malloc(64 << 10)));
    std::memset(blocks.back(), i, 64 << 10);  // touched, as a driver's buffer is
  }
  char* const end_full = static_cast<char*>(sbrk(0));
  for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) std::free(*it);
  return static_cast<long>(end_full - static_cast<char*>(sbrk(0)));
}

TEST(DriverHeap, AGlContextKeepsTheHeapFreedBetweenFrames) {
  const auto context = make_offscreen_context(64, 64);
  EXPECT_EQ(heap_given_back(), 0) << "glibc handed the freed top of the heap to the kernel";
}
#endif

}  // namespace
}  // namespace isoemp
