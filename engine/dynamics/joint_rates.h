#pragma once

#include <Eigen/Core>

namespace isoemp {

// Joint velocity and acceleration of a sampled path q (T x dof, step dt) by finite
// differences: central inside, one-sided at the two ends (the acceleration at an end is its
// neighbour's). One definition for the limits cost, the verdict, the replay and the exports.
Eigen::MatrixXd joint_velocities(const Eigen::MatrixXd& q, double dt);
// The accelerations of the same path (T x dof, [rad/s^2]; [m/s^2] for a prismatic joint).
Eigen::MatrixXd joint_accelerations(const Eigen::MatrixXd& q, double dt);

// Joint jerk by third differences, (q_t+2 - 3 q_t+1 + 3 q_t - q_t-1) / dt^3, from the rest
// before the first sample and after the last (the samples are held there): T x dof.
Eigen::MatrixXd joint_jerks(const Eigen::MatrixXd& q, double dt);

// The same into a given matrix: once it has the size, nothing allocates (the cost's hot path).
void joint_velocities(const Eigen::MatrixXd& q, double dt, Eigen::MatrixXd& qd);
// The accelerations into a given matrix, as joint_velocities above.
void joint_accelerations(const Eigen::MatrixXd& q, double dt, Eigen::MatrixXd& qdd);

// True only if every entry of joint_velocities and joint_accelerations of q is at most its
// joint's limit in magnitude (limits: dof entries each), told without their divisions: each
// difference against the limit times the divisor, less a margin for that product's
// rounding. False also when too close to tell, or when a limit is not finite and positive.
bool joint_rates_within(const Eigen::MatrixXd& q, double dt, const Eigen::VectorXd& max_velocity,
                        const Eigen::VectorXd& max_acceleration);

}  // namespace isoemp
