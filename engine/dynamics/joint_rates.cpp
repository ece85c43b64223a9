#include "dynamics/joint_rates.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/cpu_dispatch.h"

namespace isoemp {
namespace {

// A difference x with |x| <= rate_bound(L, h) has fl(|x| / h) <= L: the bound, L h (1 -
// 2^-50) rounded twice, stays below L h (1 - 2^-51), and rounding a quotient below L gives at
// most L. NaN unless the bound is a finite normal number (then no such guarantee).
double rate_bound(double limit, double divisor) {
  const double bound = limit * divisor * (1.0 - 0x1p-50);
  return bound >= std::numeric_limits<double>::min() && bound <= std::numeric_limits<double>::max()
             ? bound
             : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

// AVX2 clones: twice as many of the divisions at once, the same bits.
ISOEMP_AVX2_CLONE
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

ISOEMP_AVX2_CLONE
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

// Four steps at a time in GCC's vectors (the AVX2 clone runs them in one register): |d| <= b
// as -b <= d <= b, which a NaN fails as it fails every comparison.
ISOEMP_AVX2_CLONE
bool joint_rates_within(const Eigen::MatrixXd& q, double dt, const Eigen::VectorXd& max_velocity,
                        const Eigen::VectorXd& max_acceleration) {
  typedef double Four __attribute__((vector_size(32)));
  typedef decltype(Four{} <= Four{}) FourMasks;  // all bits set where true
  const Eigen::Index T = q.rows();
  if (T < 3 || max_velocity.size() != q.cols() || max_acceleration.size() != q.cols()) {
    return false;
  }
  const auto within = [](double d, double bound) { return -bound <= d && d <= bound; };
  // The differences exactly as joint_velocities and joint_accelerations form them, each
  // against the bound for its divisor (a NaN bound fails every comparison too).
  for (Eigen::Index j = 0; j < q.cols(); ++j) {
    const double at_ends = rate_bound(max_velocity[j], dt);
    const double central = rate_bound(max_velocity[j], 2.0 * dt);
    const double second = rate_bound(max_acceleration[j], dt * dt);
    const double* const x = q.col(j).data();
    // The accelerations at the ends repeat their neighbours'.
    if (!within(x[1] - x[0], at_ends) || !within(x[T - 1] - x[T - 2], at_ends)) return false;
    const Four v = {central, central, central, central};
    const Four a = {second, second, second, second};
    FourMasks ok = ~FourMasks{};
    Eigen::Index t = 1;
    for (; t + 4 < T; t += 4) {  // steps t .. t + 3, each with both neighbours
      Four before, at, after;
      std::memcpy(&before, x + t - 1, sizeof before);
      std::memcpy(&at, x + t, sizeof at);
      std::memcpy(&after, x + t + 1, sizeof after);
      const Four velocity = after - before;
      const Four acceleration = after - 2.0 * at + before;
      ok &= (-v <= velocity) & (velocity <= v) & (-a <= acceleration) & (acceleration <= a);
    }
    if (!(ok[0] & ok[1] & ok[2] & ok[3])) return false;
    for (; t + 1 < T; ++t) {
      if (!within(x[t + 1] - x[t - 1], central) ||
          !within(x[t + 1] - 2.0 * x[t] + x[t - 1], second)) {
        return false;
      }
    }
  }
  return true;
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

Eigen::MatrixXd joint_jerks(const Eigen::MatrixXd& q, double dt) {
  const Eigen::Index T = q.rows();
  Eigen::MatrixXd j(T, q.cols());
  const auto at = [&](Eigen::Index t) { return q.row(std::clamp<Eigen::Index>(t, 0, T - 1)); };
  const double inv = 1.0 / (dt * dt * dt);
  for (Eigen::Index t = 0; t < T; ++t)
    j.row(t) = (at(t + 2) - 3.0 * at(t + 1) + 3.0 * at(t) - at(t - 1)) * inv;
  return j;
}

}  // namespace isoemp
