#pragma once

#include <optional>
#include <string>
#include <vector>

namespace isoemp {

// How to read a capture file and prepare it into a Demonstration (docs/captures.md).
struct DemonstrationOptions {
  std::string format;                // "csv", "trc", "c3d", "bvh"; "" guesses from the extension
  std::vector<std::string> markers;  // C3D/TRC: one label, or several for their mean
  std::string joint;                 // BVH: the joint to follow
  std::string up_axis = "z";         // the file's up axis ("x", "y", "z"), turned onto +z
  std::string units;                 // "m", "cm", "mm"; "" means as the file states
  std::optional<double> rate;        // CSV without a time column: its sample rate [Hz]

  // What to keep: times from the first frame [s], or frames counted from 1 (inclusive).
  struct Trim {
    std::optional<double> start, end;
    std::optional<int> first_frame, last_frame;
  } trim;
  // At most one: a new rate [Hz], or a sample count over the same duration.
  struct Resample {
    std::optional<double> rate;
    std::optional<int> samples;
  } resample;

  // The point of the prepared path put at D's origin (scaling is about it): "file" keeps the
  // file's coordinates, "first" moves the first sample there, "centroid" the path's mean.
  std::string origin = "file";
  double max_gap = 0.1;  // longest run of invalid samples filled by interpolation [s]
  int smooth = 0;        // centred moving-average window in samples (odd); 0 or 1: off
};

}  // namespace isoemp
