#pragma once

#include <optional>

#include <Eigen/Core>

namespace isoemp {

// A point the trajectory X (in W) must pass at a time: optionally with an orientation of the
// end frame (6D IK mode) and a speed there, the magnitude of the velocity projected onto the
// horizontal x-y plane (as at the ball in the paper's golf experiment).
struct ViaPoint {
  double time = 0.0;  // [s] from the start of the demonstration
  // As the scene wrote it: a fraction of the demonstration's duration in [0, 1] instead of a
  // time (build_problem resolves it to `time`; a scene keeps it through a capture change).
  std::optional<double> phase;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::optional<Eigen::Matrix3d> orientation;
  std::optional<double> speed;  // [m/s]
  double tolerance = 0.01;      // [m]: met when the robot's FK path passes within it
};

}  // namespace isoemp
