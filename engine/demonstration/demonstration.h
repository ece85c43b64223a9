#pragma once

#include <string>

#include <Eigen/Core>

namespace isoemp {

// A demonstrated end-effector trajectory X_H in its own frame D, uniformly sampled.
struct Demonstration {
  std::string source;        // the file it came from
  Eigen::VectorXd t;         // T sample times [s], from 0
  Eigen::MatrixXd position;  // T x 3 [m]

  int samples() const { return static_cast<int>(t.size()); }
  double dt() const { return samples() > 1 ? (t[samples() - 1] - t[0]) / (samples() - 1) : 0.0; }
  double duration() const { return samples() > 1 ? t[samples() - 1] - t[0] : 0.0; }
};

}  // namespace isoemp
