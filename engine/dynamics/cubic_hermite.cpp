#include "dynamics/cubic_hermite.h"

#include <algorithm>

namespace isoemp {

void cubic_hermite(const Eigen::MatrixXd& q, const Eigen::MatrixXd& v, double dt, double time,
                   Eigen::VectorXd& q_d, Eigen::VectorXd& qd_d, Eigen::VectorXd& qdd_d) {
  const Eigen::Index T = q.rows();
  const double x = std::clamp(time / dt, 0.0, static_cast<double>(T - 1));
  const Eigen::Index k = std::min<Eigen::Index>(static_cast<Eigen::Index>(x), T - 2);
  const double s = x - static_cast<double>(k);
  const Eigen::VectorXd p0 = q.row(k).transpose(), p1 = q.row(k + 1).transpose();
  const Eigen::VectorXd m0 = v.row(k).transpose() * dt, m1 = v.row(k + 1).transpose() * dt;
  const double s2 = s * s, s3 = s2 * s;
  q_d = (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 +
        (s3 - s2) * m1;
  qd_d = ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * p1 +
          (3 * s2 - 2 * s) * m1) /
         dt;
  qdd_d =
      ((12 * s - 6) * p0 + (6 * s - 4) * m0 + (-12 * s + 6) * p1 + (6 * s - 2) * m1) / (dt * dt);
}

}  // namespace isoemp
