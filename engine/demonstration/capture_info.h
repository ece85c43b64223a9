#pragma once

#include <string>
#include <vector>

namespace isoemp {

// What a capture file offers, for `isoemp import FILE --list` and for messages.
struct CaptureInfo {
  std::string source;
  std::string format;  // "csv", "trc", "c3d" or "bvh"
  std::string units;   // as the file states them (BVH: the assumed unit)
  double rate = 0.0;   // frames per second
  int frames = 0;
  std::vector<std::string> points;  // marker labels (C3D, TRC), joints (BVH), columns (CSV)
  std::string note;                 // e.g. the processor type of a C3D
};

}  // namespace isoemp
