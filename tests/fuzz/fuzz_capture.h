#pragma once

#include "common/error.h"
#include "demonstration/demonstration_loader.h"
#include "fuzz_support.h"

namespace isoemp::fuzz {

// One capture format: list what the file offers, then load it the way a scene does
// (read_capture_track + prepare_demonstration, i.e. load_demonstration) following its first
// marker or joint. Only isoemp::Error may come out; anything else reaches libFuzzer.
inline int fuzz_capture(const char* format, const std::uint8_t* data, std::size_t size) {
  const std::string path = write_input(std::string("input.") + format, data, size);
  DemonstrationOptions options;
  options.format = format;
  try {
    const CaptureInfo info = inspect_capture(path, options);
    if (!info.points.empty()) {
      if (std::string(format) == "bvh") {
        options.joint = info.points.front();
      } else if (std::string(format) != "csv") {
        options.markers = {info.points.front()};
      }
    }
  } catch (const Error&) {
  }
  try {
    load_demonstration(path, options);
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace isoemp::fuzz
