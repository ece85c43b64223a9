#include "dynamics/joint_rates.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace isoemp {
namespace {

// What joint_rates_within stands for, from the rates themselves.
bool rates_within(const Eigen::MatrixXd& q, double dt, const Eigen::VectorXd& max_velocity,
                  const Eigen::VectorXd& max_acceleration) {
  const Eigen::MatrixXd qd = joint_velocities(q, dt), qdd = joint_accelerations(q, dt);
  for (Eigen::Index j = 0; j < q.cols(); ++j) {
    if (!(qd.col(j).cwiseAbs().maxCoeff() <= max_velocity[j])) return false;
    if (!(qdd.col(j).cwiseAbs().maxCoeff() <= max_acceleration[j])) return false;
  }
  return true;
}

Eigen::VectorXd largest(const Eigen::MatrixXd& rate) {
  return rate.cwiseAbs().colwise().maxCoeff().transpose();
}

// Random paths against limits at and around their own largest rates: "within" is never said
// of a path that exceeds a limit, not even by the last bit, and is said once the limits
// leave a margin of a part in 1e12.
TEST(JointRates, WithinNeverClaimsAPathThatExceeds) {
  std::srand(3);
  const double dt = 1.0 / 15.0;
  int claimed = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::MatrixXd q = Eigen::MatrixXd::Random(40, 3) * 0.1;
    const Eigen::VectorXd v = largest(joint_velocities(q, dt));
    const Eigen::VectorXd a = largest(joint_accelerations(q, dt));
    for (double factor : {0.5, 1.0 - 1e-16, 1.0, 1.0 + 2e-16, 1.0 + 1e-12, 2.0}) {
      for (int which = 0; which < 3; ++which) {
        // One joint's velocity or acceleration limit at the factor, the others roomy.
        Eigen::VectorXd max_velocity = 2.0 * v, max_acceleration = 2.0 * a;
        if (which < 2) {
          max_velocity[which] = std::nextafter(factor * v[which], 0.0);
          if (factor >= 1.0) max_velocity[which] = factor * v[which];
        } else {
          max_acceleration[0] = factor * a[0];
        }
        const bool within = joint_rates_within(q, dt, max_velocity, max_acceleration);
        if (within) {
          ++claimed;
          EXPECT_TRUE(rates_within(q, dt, max_velocity, max_acceleration))
              << "trial " << trial << " factor " << factor;
        }
        if (factor >= 1.0 + 1e-12) EXPECT_TRUE(within) << "trial " << trial;
        if (factor <= 1.0 - 1e-16 && which < 2) EXPECT_FALSE(within) << "trial " << trial;
      }
    }
  }
  EXPECT_GE(claimed, 200 * 3 * 2);  // at least the margins of 1e-12 and 2
}

TEST(JointRates, WithinIsFalseWhenItCannotTell) {
  const double dt = 0.1;
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(5, 2);
  const Eigen::VectorXd roomy = Eigen::VectorXd::Constant(2, 1.0);
  EXPECT_TRUE(joint_rates_within(q, dt, roomy, roomy));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(joint_rates_within(q, dt, Eigen::Vector2d(1.0, inf), roomy));
  EXPECT_FALSE(joint_rates_within(q, dt, roomy, Eigen::Vector2d(0.0, 1.0)));
  EXPECT_FALSE(joint_rates_within(q, dt, Eigen::VectorXd::Constant(3, 1.0), roomy));
  EXPECT_FALSE(joint_rates_within(q.topRows(2), dt, roomy, roomy));  // no central differences
  q(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(joint_rates_within(q, dt, roomy, roomy));
  // Long enough for the four-step vectors, a NaN or an excess at any step.
  for (int t = 0; t < 13; ++t) {
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), 0.3, -0.3}) {
      Eigen::MatrixXd path = Eigen::MatrixXd::Zero(13, 2);
      EXPECT_TRUE(joint_rates_within(path, dt, roomy, Eigen::VectorXd::Constant(2, 100.0)));
      path(t, 1) = bad;  // 1.5 rad/s (3 at an end) against 1
      EXPECT_FALSE(joint_rates_within(path, dt, roomy, Eigen::VectorXd::Constant(2, 100.0)))
          << "step " << t << " value " << bad;
    }
  }
}

}  // namespace
}  // namespace isoemp
