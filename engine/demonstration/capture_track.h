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
};

}  // namespace isoemp
