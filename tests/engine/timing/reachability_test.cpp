#include "timing/reachability.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace isoemp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One point with |u| <= 2 and x <= 4, plus the next point's set [1, 3] on x + 2 ds u.
PathConstraints one_point() {
  PathConstraints c(1);
  c.x_max[0] = 4.0;
  c.a.resize(1, 1);
  c.b.resize(1, 1);
  c.lo.resize(1, 1);
  c.hi.resize(1, 1);
  c.a(0, 0) = 1.0;
  c.b(0, 0) = 0.0;
  c.lo(0, 0) = -2.0;
  c.hi(0, 0) = 2.0;
  c.rows.push_back({0, LimitKind::kAcceleration, 2.0});
  return c;
}

TEST(Reachability, StageRangeIsTheLinearProgramsOptimum) {
  const PathConstraints c = one_point();
  double lo = 0, hi = 0;
  // x + 2 * 0.25 u in [1, 3], |u| <= 2: x in [1 - 1, 3 + 1] = [0, 4].
  stage_x_range(c, 0, 0.25, 1.0, 3.0, lo, hi);
  EXPECT_DOUBLE_EQ(lo, 0.0);
  EXPECT_DOUBLE_EQ(hi, 4.0);
  // With ds = 0.1: x in [1 - 0.4, 3 + 0.4].
  stage_x_range(c, 0, 0.1, 1.0, 3.0, lo, hi);
  EXPECT_NEAR(lo, 0.6, 1e-15);
  EXPECT_NEAR(hi, 3.4, 1e-15);
  double ulo = 0, uhi = 0;
  stage_u_range(c, 0, 3.0, 0.1, 1.0, 3.0, ulo, uhi);  // u in [(1-3)/0.2, 0] and [-2, 2]
  EXPECT_DOUBLE_EQ(ulo, -2.0);
  EXPECT_NEAR(uhi, 0.0, 1e-15);
  stage_x_range(c, 0, 0.1, 5.0, kInf, lo, hi);  // x >= 5 - 0.4 > x_max: empty
  EXPECT_GT(lo, hi);
}

TEST(Reachability, BangBangOnAStraightPathReachesThePeakSpeed) {
  // s'' in [-1, 1] on s in [0, 1] from rest to rest: x peaks at 1 in the middle (v^2 = 2 a s).
  const int N = 100;
  PathConstraints c(N + 1);
  c.x_max.setConstant(kInf);
  c.a = Eigen::MatrixXd::Ones(N + 1, 1);
  c.b = Eigen::MatrixXd::Zero(N + 1, 1);
  c.lo = Eigen::MatrixXd::Constant(N + 1, 1, -1.0);
  c.hi = Eigen::MatrixXd::Constant(N + 1, 1, 1.0);
  c.rows.push_back({0, LimitKind::kAcceleration, 1.0});
  c.x_max[N] = 0.0;  // stop at the end
  const PathProfile p = reachability_profile(c, Eigen::VectorXd::Constant(N, 1.0 / N), 0.0);
  ASSERT_TRUE(p.feasible);
  EXPECT_NEAR(p.x[N / 2], 1.0, 1e-12);
  EXPECT_EQ(p.x[0], 0.0);
  EXPECT_NEAR(p.x[N], 0.0, 1e-12);
  for (int i = 0; i < N; ++i) EXPECT_LE(std::abs(p.u[i]), 1.0 + 1e-12);
}

TEST(Reachability, AnEmptySetIsReportedWhereItIs) {
  const int N = 10;
  PathConstraints c(N + 1);
  c.x_max.setConstant(1.0);
  c.a = Eigen::MatrixXd::Zero(N + 1, 1);
  c.b = Eigen::MatrixXd::Zero(N + 1, 1);
  c.lo = Eigen::MatrixXd::Constant(N + 1, 1, -1.0);
  c.hi = Eigen::MatrixXd::Constant(N + 1, 1, 1.0);
  c.lo(7, 0) = 0.5;  // 0 * u + 0 * x >= 0.5: nothing at point 7
  c.rows.push_back({0, LimitKind::kTorque, 1.0});
  const PathProfile p = reachability_profile(c, Eigen::VectorXd::Constant(N, 0.1), kInf);
  EXPECT_FALSE(p.feasible);
  EXPECT_EQ(p.failed_at, 7);
}

}  // namespace
}  // namespace isoemp
