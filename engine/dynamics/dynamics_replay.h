#pragma once

#include <string>

#include <Eigen/Core>

#include "dynamics/joint_limits.h"
#include "kinematics/robot_model.h"

namespace isoemp {

// How the Bullet replay runs: its rate [Hz], the PD gains' natural frequency [rad/s], gravity
// [m/s^2, in the base frame].
struct ReplaySettings {
  double rate = 1000.0;             // simulation and control rate [Hz]
  double natural_frequency = 40.0;  // of the PD error dynamics [rad/s], critically damped
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);
};

// A result's joint path q(t) played on a Bullet btMultiBody built from the RobotModel (its
// joints, URDF inertials and gravity): computed-torque control, tau = ID(q, qd, qdd_d +
// Kp (q_d - q) + Kd (qd_d - qd)) with our inverse dynamics, saturated at the effort limits.
// The reference between samples is the cubic Hermite of q and its finite-difference velocity.
struct DynamicsReplay {
  Eigen::VectorXd t;               // N simulation steps
  Eigen::MatrixXd q_sim;           // N x dof, Bullet's joint positions
  Eigen::MatrixXd tau;             // N x dof, the applied (saturated) torques
  Eigen::MatrixXd executed;        // N x 3, FK of q_sim: the end effector executed
  Eigen::VectorXd distance;        // N, from the FK path (FK of the reference at the same time)
  double mean_error = 0.0;         // [m]
  double max_error = 0.0;          // [m]
  double peak_torque_ratio = 0.0;  // max |tau requested| / effort
  int peak_joint = 0;
  int saturated_steps = 0;  // steps where some joint's torque was clipped
};

// Throws Error when a joint has no inertial or no effort limit. `effort` may be empty (then
// the URDF's efforts are the limits).
DynamicsReplay replay_dynamics(const RobotModel& model, const Eigen::VectorXd& effort,
                               const Eigen::MatrixXd& q, double dt,
                               const ReplaySettings& settings = {});

// dynamics.csv: t, q_sim_<joint>..., tau_<joint>..., x, y, z, distance.
std::string dynamics_csv(const RobotModel& model, const DynamicsReplay& replay);

// "dynamics: mean/max end-effector tracking error ... m, peak torque/effort ..., saturated steps
// ..."
std::string replay_line(const RobotModel& model, const DynamicsReplay& replay);

}  // namespace isoemp
