#pragma once

#include <Eigen/Core>

namespace isoemp {

// The cubic Hermite through the samples of q (T x dof, step dt) with the velocities v
// (joint_velocities of q): position, velocity and acceleration at `time`, clamped to the
// path's span. One interpolation for the dynamics replay's reference and the exports'
// resampling; it passes through every sample, so the end points are kept.
void cubic_hermite(const Eigen::MatrixXd& q, const Eigen::MatrixXd& v, double dt, double time,
                   Eigen::VectorXd& q_d, Eigen::VectorXd& qd_d, Eigen::VectorXd& qdd_d);

}  // namespace isoemp
