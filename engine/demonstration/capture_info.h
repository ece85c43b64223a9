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
  // C3D (empty elsewhere but valid_fraction, see below), one per point: the file's description, the
  // fraction of the frames where the point is valid, and what the reader did to its label ("" when
  // nothing).
  std::vector<std::string> descriptions;
  std::vector<double> valid_fraction;
  std::vector<std::string> label_notes;
  // TRC: the valid fraction per marker too (empty cells are lost samples).
  // BVH only, one per joint: the index of its parent joint in `points`, -1 for the root.
  std::vector<int> parents;
  std::string manufacturer;           // C3D MANUFACTURER:COMPANY, SOFTWARE, VERSION, when given
  std::vector<std::string> warnings;  // where the file disagreed with itself, and what was read
};

}  // namespace isoemp
