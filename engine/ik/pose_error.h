#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace isoemp {

// Rotation vector (axis * angle, base frame) that turns `current` into `target`.
// The log map read off the matrix directly (cheaper than AngleAxis), with AngleAxis kept for
// angles near pi where the skew part vanishes.
inline Eigen::Vector3d rotation_error(const Eigen::Matrix3d& target,
                                      const Eigen::Matrix3d& current) {
  const Eigen::Matrix3d R = target * current.transpose();
  const Eigen::Vector3d v(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  const double sin2 = v.norm();         // 2 sin(angle)
  const double cos2 = R.trace() - 1.0;  // 2 cos(angle)
  if (cos2 > -1.99) {
    const double angle = std::atan2(sin2, cos2);
    return sin2 < 1e-12 ? Eigen::Vector3d(0.5 * v) : Eigen::Vector3d(v * (angle / sin2));
  }
  const Eigen::AngleAxisd aa(R);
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
