#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "kinematics/robot_model.h"

namespace isoemp {

// The scene's "limits" block (docs/limits-and-timing.md): how the URDF's limits are used.
struct LimitSettings {
  bool enabled = true;
  double velocity_scale = 1.0;       // a safety fraction of the URDF velocity
  std::vector<double> acceleration;  // empty: the robot's rule; one value, or one per joint
  // "acceleration": "none": no acceleration limit (the 5 x velocity rule is ours, not a
  // manufacturer's); velocity and torque still hold.
  bool acceleration_none = false;
  std::vector<double> jerk;  // empty: none; one value, or one per joint [rad/s^3 or m/s^3]
  double effort_scale = 1.0;
  // The v4 cost term charges a joint rate from this fraction of its limit on: the search then
  // aims just inside the limit that the verdict checks, rather than pressing against it.
  double charge_from = 0.97;
};

// The limits a result must keep, per joint [rad/s, rad/s^2, N m; m/s, m/s^2, N for prismatic
// joints]. Empty vectors when the limits are disabled.
struct JointLimits {
  Eigen::VectorXd velocity;
  Eigen::VectorXd acceleration;  // +inf where none is kept
  Eigen::VectorXd effort;
  Eigen::VectorXd jerk;  // empty: no jerk limit
  bool empty() const { return velocity.size() == 0; }
};

// Throws Error naming `where` (e.g. "scene.json: limits.acceleration") or the URDF joint when
// a limit is missing, zero or of the wrong count.
JointLimits joint_limits(const RobotModel& model, const LimitSettings& settings,
                         const std::string& where);

}  // namespace isoemp
