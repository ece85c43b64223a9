#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace isoemp {

// A demonstrated end-effector trajectory X_H in its own frame D, uniformly sampled.
struct Demonstration {
  std::string source;        // the file it came from
  Eigen::VectorXd t;         // T sample times [s], from 0
  Eigen::MatrixXd position;  // T x 3 [m]
  // Empty, or T orientations of the demonstrated frame in D (BVH joints, CSV quaternions).
  std::vector<Eigen::Quaterniond> orientation;

  // What the reader found, for reports: the file's frame rate [Hz] and length unit, and how
  // many invalid samples preparation filled by interpolation.
  double rate = 0.0;
  std::string units = "m";
  int filled_samples = 0;

  int samples() const { return static_cast<int>(t.size()); }
  double dt() const { return samples() > 1 ? (t[samples() - 1] - t[0]) / (samples() - 1) : 0.0; }
  double duration() const { return samples() > 1 ? t[samples() - 1] - t[0] : 0.0; }
  bool has_orientation() const { return !orientation.empty(); }
};

}  // namespace isoemp
