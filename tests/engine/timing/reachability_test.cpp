#include "timing/reachability.h"

#include <cmath>
#include <limits>
#include <random>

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

// On random stages (rows of both points, as acceleration and torque rows are), the range of x
// is the LP's: at its ends some u keeps every bound, a little past them none does.
TEST(Reachability, StageRangeEndsAreFeasibleAndNothingPastThemIs) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int nonempty = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const int rows = 1 + trial % 9;
    PathConstraints c(2);
    c.x_max.setConstant(5.0 + 4.0 * unit(rng));
    for (Eigen::MatrixXd* m : {&c.a, &c.b, &c.lo, &c.hi}) m->resize(2, rows);
    for (int r = 0; r < rows; ++r) {
      for (int i = 0; i < 2; ++i) {
        c.a(i, r) = unit(rng);
        c.b(i, r) = unit(rng);
        const double width = 0.5 + 2.0 * (unit(rng) + 1.0);
        c.lo(i, r) = -width + 0.3 * unit(rng);
        c.hi(i, r) = width + 0.3 * unit(rng);
      }
      c.rows.push_back({r, LimitKind::kTorque, 1.0});
    }
    const double ds = 0.01 + 0.05 * (unit(rng) + 1.0);
    const double next_lo = 0.5 * (unit(rng) + 1.0), next_hi = next_lo + 3.0 * (unit(rng) + 1.0);
    double lo = 0.0, hi = 0.0;
    stage_x_range(c, 0, ds, next_lo, next_hi, lo, hi);
    // Some u keeps every bound at x, to within `slack` of the bounds on u.
    const auto feasible = [&](double x, double slack) {
      double u_lo = 0.0, u_hi = 0.0;
      stage_u_range(c, 0, x, ds, next_lo, next_hi, u_lo, u_hi);
      return x >= 0.0 && x <= c.x_max[0] && u_lo <= u_hi + slack * (1.0 + std::abs(u_hi));
    };
    const double slack = 1e-9;
    if (!(lo <= hi)) {
      for (double x = 0.0; x <= c.x_max[0]; x += c.x_max[0] / 200.0)
        EXPECT_FALSE(feasible(x, -1e-6))
            << "trial " << trial << ": x = " << x << " is feasible in an empty range";
      continue;
    }
    ++nonempty;
    const double eps = 1e-6 * (1.0 + hi);
    EXPECT_TRUE(feasible(lo, slack)) << "trial " << trial << ": lo " << lo;
    EXPECT_TRUE(feasible(hi, slack)) << "trial " << trial << ": hi " << hi;
    EXPECT_TRUE(feasible(0.5 * (lo + hi), slack)) << "trial " << trial;
    EXPECT_FALSE(feasible(hi + eps, slack)) << "trial " << trial << ": past hi " << hi;
    if (lo > eps) {
      EXPECT_FALSE(feasible(lo - eps, slack)) << "trial " << trial << ": below lo " << lo;
    }
  }
  EXPECT_GT(nonempty, 100);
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
