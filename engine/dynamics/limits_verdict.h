#pragma once

#include <string>

#include <Eigen/Core>

#include "dynamics/joint_limits.h"
#include "kinematics/robot_model.h"

namespace isoemp {

// Whether a joint path keeps the robot's limits (summary.json "limits"): per joint the peak
// |qd|, |qdd| and |tau| over their limits. The torques come from inverse dynamics of
// (q, qd, qdd) with the URDF inertials and gravity; a robot without inertials gets no torque
// ratios.
struct LimitsVerdict {
  static constexpr double kTolerance = 1.01;  // "within 1 %"
  Eigen::VectorXd velocity_ratio;
  Eigen::VectorXd acceleration_ratio;
  Eigen::VectorXd torque_ratio;  // empty without inertials
  Eigen::VectorXd jerk_ratio;    // empty without a jerk limit (third differences)
  bool executable = true;
  // The largest ratio, its joint and what it limits ("velocity", "acceleration", "torque",
  // "jerk").
  double worst_ratio = 0.0;
  int worst_joint = -1;
  std::string worst_kind;
};

// The verdict on the joint path q (T x dof, samples dt [s] apart) against `limits`.
LimitsVerdict limits_verdict(const RobotModel& model, const JointLimits& limits,
                             const Eigen::MatrixXd& q, double dt);

// The smallest time scale s (the path played s times slower: dt * s) whose verdict is
// executable, found by bisection in [1/16, 64] (the ratios fall as s grows); +inf when even
// the slowest fails (gravity alone beyond an effort).
double executable_time_scale(const RobotModel& model, const JointLimits& limits,
                             const Eigen::MatrixXd& q, double dt);

// "executable" or "exceeds limits: a1_joint velocity 2.7x".
std::string verdict_text(const RobotModel& model, const LimitsVerdict& verdict);

}  // namespace isoemp
