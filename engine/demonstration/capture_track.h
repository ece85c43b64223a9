#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace isoemp {

// One point of a capture as the file holds it, before preparation: the file's units and
// axes, every frame, invalid samples flagged rather than dropped.
struct CaptureTrack {
  std::string source;                           // the file
  std::string format;                           // "csv", "trc", "c3d" or "bvh"
  std::string units;                            // length unit of `position`: "m", "cm" or "mm"
  double rate = 0.0;                            // frames per second
  Eigen::VectorXd t;                            // T times [s] from the first frame
  Eigen::MatrixXd position;                     // T x 3 in `units`
  std::vector<bool> valid;                      // T; false where the capture lost the point
  std::vector<Eigen::Quaterniond> orientation;  // empty, or T
  std::vector<std::string> points;    // the markers whose mean this is, or the joint, as labelled
  std::vector<std::string> warnings;  // where the file disagreed with itself, and what was read

  // T frames at a fixed rate, all valid, positions zero: what the readers fill in.
  static CaptureTrack uniform(const std::string& source, const std::string& format,
                              const std::string& units, double rate, int T) {
    CaptureTrack track;
    track.source = source;
    track.format = format;
    track.units = units;
    track.rate = rate;
    track.t = Eigen::VectorXd::LinSpaced(T, 0.0, (T - 1) / rate);
    track.position = Eigen::MatrixXd::Zero(T, 3);
    track.valid.assign(T, true);
    return track;
  }
};

}  // namespace isoemp
