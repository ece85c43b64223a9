#include "dynamics/joint_rates.h"

namespace isoemp {

Eigen::MatrixXd joint_velocities(const Eigen::MatrixXd& q, double dt) {
  const Eigen::Index T = q.rows();
  Eigen::MatrixXd qd = Eigen::MatrixXd::Zero(T, q.cols());
  if (T < 2) return qd;
  for (Eigen::Index t = 1; t + 1 < T; ++t) qd.row(t) = (q.row(t + 1) - q.row(t - 1)) / (2.0 * dt);
  qd.row(0) = (q.row(1) - q.row(0)) / dt;
  qd.row(T - 1) = (q.row(T - 1) - q.row(T - 2)) / dt;
  return qd;
}

Eigen::MatrixXd joint_accelerations(const Eigen::MatrixXd& q, double dt) {
  const Eigen::Index T = q.rows();
  Eigen::MatrixXd qdd = Eigen::MatrixXd::Zero(T, q.cols());
  if (T < 3) return qdd;
  for (Eigen::Index t = 1; t + 1 < T; ++t)
    qdd.row(t) = (q.row(t + 1) - 2.0 * q.row(t) + q.row(t - 1)) / (dt * dt);
  qdd.row(0) = qdd.row(1);
  qdd.row(T - 1) = qdd.row(T - 2);
  return qdd;
}

}  // namespace isoemp
