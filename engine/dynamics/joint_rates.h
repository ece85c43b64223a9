#pragma once

#include <Eigen/Core>

namespace isoemp {

// Joint velocity and acceleration of a sampled path q (T x dof, step dt) by finite
// differences: central inside, one-sided at the two ends (the acceleration at an end is its
// neighbour's). One definition for the limits cost, the verdict, the replay and the exports.
Eigen::MatrixXd joint_velocities(const Eigen::MatrixXd& q, double dt);
Eigen::MatrixXd joint_accelerations(const Eigen::MatrixXd& q, double dt);

// The same into a given matrix: once it has the size, nothing allocates (the cost's hot path).
void joint_velocities(const Eigen::MatrixXd& q, double dt, Eigen::MatrixXd& qd);
void joint_accelerations(const Eigen::MatrixXd& q, double dt, Eigen::MatrixXd& qdd);

}  // namespace isoemp
