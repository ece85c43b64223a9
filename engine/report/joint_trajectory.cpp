#include "report/joint_trajectory.h"

#include <cmath>

#include "common/error.h"
#include "dynamics/cubic_hermite.h"
#include "dynamics/joint_rates.h"

namespace isoemp {

JointTrajectory make_joint_trajectory(std::vector<std::string> joint_names,
                                      std::vector<bool> revolute, const Eigen::MatrixXd& q,
                                      double dt) {
  JointTrajectory j;
  j.joint_names = std::move(joint_names);
  j.revolute = std::move(revolute);
  j.dt = dt;
  j.positions = q;
  j.velocities = joint_velocities(q, dt);
  j.accelerations = joint_accelerations(q, dt);
  j.time_from_start = Eigen::VectorXd::LinSpaced(q.rows(), 0.0, dt * (q.rows() - 1));
  return j;
}

JointTrajectory resample_joint_trajectory(const JointTrajectory& in, double rate) {
  if (!(rate > 0.0) || !std::isfinite(rate)) {
    throw Error("--rate: expected a rate > 0 Hz, got " + std::to_string(rate));
  }
  const double duration = in.dt * static_cast<double>(in.positions.rows() - 1);
  const double step = 1.0 / rate;
  // Ticks 0 .. N-1 cover the duration; the last one is at or just after the end.
  const Eigen::Index N = static_cast<Eigen::Index>(std::ceil(duration * rate - 1e-9)) + 1;
  if (N > 100000000) throw Error("--rate: " + std::to_string(N) + " samples are too many");
  Eigen::MatrixXd q(std::max<Eigen::Index>(N, 2), in.positions.cols());
  Eigen::VectorXd q_d, qd_d, qdd_d;
  for (Eigen::Index k = 0; k < q.rows(); ++k) {
    const double t = std::min(static_cast<double>(k) * step, duration);
    cubic_hermite(in.positions, in.velocities, in.dt, t, q_d, qd_d, qdd_d);
    q.row(k) = q_d.transpose();
  }
  q.row(0) = in.positions.row(0);  // exactly, not through the polynomial's rounding
  q.row(q.rows() - 1) = in.positions.row(in.positions.rows() - 1);
  return make_joint_trajectory(in.joint_names, in.revolute, q, step);
}

}  // namespace isoemp
