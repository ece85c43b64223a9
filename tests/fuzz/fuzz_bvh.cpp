// libFuzzer target: the BVH reader, through load_demonstration.
#include "fuzz_capture.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return isoemp::fuzz::fuzz_capture("bvh", data, size);
}
