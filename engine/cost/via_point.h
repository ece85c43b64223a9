#pragma once

#include <optional>

#include <Eigen/Core>

namespace isoemp {

// A point the trajectory X (in W) must pass at a time: optionally with an orientation of the
// end frame (6D IK mode) and a speed there, the magnitude of the velocity projected onto the
// horizontal x-y plane (as at the ball in the paper's golf experiment).
struct ViaPoint {
  double time = 0.0;  // [s] from the start of the demonstration
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::optional<Eigen::Matrix3d> orientation;
  std::optional<double> speed;  // [m/s]
};

}  // namespace isoemp
