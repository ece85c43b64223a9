#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace isoemp {

// Rotation vector (axis * angle, base frame) that turns `current` into `target`.
inline Eigen::Vector3d rotation_error(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current) {
  const Eigen::AngleAxisd aa(target * current.transpose());
  return aa.axis() * aa.angle();
}

// The weighted residual a solver drives to zero: M = 3 position, M = 6 position and
// orientation_weight * rotation error.
template <int M>
Eigen::Matrix<double, M, 1> weighted_pose_error(const Eigen::Isometry3d& target,
                                                const Eigen::Isometry3d& current,
                                                double orientation_weight) {
  Eigen::Matrix<double, M, 1> e;
  e.template head<3>() = target.translation() - current.translation();
  if constexpr (M == 6) {
    e.template tail<3>() = orientation_weight * rotation_error(target.linear(), current.linear());
  }
  return e;
}

}  // namespace isoemp
