#include "dynamics/joint_rates.h"

namespace isoemp {

void joint_velocities(const Eigen::MatrixXd& q, double dt, Eigen::MatrixXd& qd) {
  const Eigen::Index T = q.rows();
  if (T < 2) {
    qd.setZero(T, q.cols());
    return;
  }
  qd.resize(T, q.cols());
  // The inner rows as whole blocks, which run down contiguous columns (a row of a
  // column-major matrix is strided): the same operations on every entry.
  qd.middleRows(1, T - 2) = (q.bottomRows(T - 2) - q.topRows(T - 2)) / (2.0 * dt);
  qd.row(0) = (q.row(1) - q.row(0)) / dt;
  qd.row(T - 1) = (q.row(T - 1) - q.row(T - 2)) / dt;
}

void joint_accelerations(const Eigen::MatrixXd& q, double dt, Eigen::MatrixXd& qdd) {
  const Eigen::Index T = q.rows();
  if (T < 3) {
    qdd.setZero(T, q.cols());
    return;
  }
  qdd.resize(T, q.cols());
  qdd.middleRows(1, T - 2) =
      (q.bottomRows(T - 2) - 2.0 * q.middleRows(1, T - 2) + q.topRows(T - 2)) / (dt * dt);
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
