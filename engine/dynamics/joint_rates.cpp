#include "dynamics/joint_rates.h"

namespace isoemp {

void joint_velocities(const Eigen::MatrixXd& q, double dt, Eigen::MatrixXd& qd) {
  const Eigen::Index T = q.rows();
  qd.setZero(T, q.cols());
  if (T < 2) return;
  for (Eigen::Index t = 1; t + 1 < T; ++t) qd.row(t) = (q.row(t + 1) - q.row(t - 1)) / (2.0 * dt);
  qd.row(0) = (q.row(1) - q.row(0)) / dt;
  qd.row(T - 1) = (q.row(T - 1) - q.row(T - 2)) / dt;
}

void joint_accelerations(const Eigen::MatrixXd& q, double dt, Eigen::MatrixXd& qdd) {
  const Eigen::Index T = q.rows();
  qdd.setZero(T, q.cols());
  if (T < 3) return;
  for (Eigen::Index t = 1; t + 1 < T; ++t)
    qdd.row(t) = (q.row(t + 1) - 2.0 * q.row(t) + q.row(t - 1)) / (dt * dt);
  qdd.row(0) = qdd.row(1);
  qdd.row(T - 1) = qdd.row(T - 2);
}

Eigen::MatrixXd joint_velocities(const Eigen::MatrixXd& q, double dt) {
  Eigen::MatrixXd qd;
  joint_velocities(q, dt, qd);
  return qd;
}

Eigen::MatrixXd joint_accelerations(const Eigen::MatrixXd& q, double dt) {
  Eigen::MatrixXd qdd;
  joint_accelerations(q, dt, qdd);
  return qdd;
}

}  // namespace isoemp
