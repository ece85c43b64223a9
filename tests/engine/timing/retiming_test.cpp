// The retiming on closed-form cases: bang-coast-bang, the triangle, the path at its own pace,
// rests, a gravity torque beyond the effort, and the torque constraint against KDL's RNE.
#include "timing/retiming.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "common/error.h"
#include "dynamics/limits_verdict.h"
#include "support/kdl_oracle.h"
#include "support/test_paths.h"
#include "timing/path_constraints.h"
#include "timing_test_robots.h"

namespace isoemp {
namespace {

JointLimits one_joint_limits(double v, double a, double effort = 100.0) {
  JointLimits l;
  l.velocity = Eigen::VectorXd::Constant(1, v);
  l.acceleration = Eigen::VectorXd::Constant(1, a);
  l.effort = Eigen::VectorXd::Constant(1, effort);
  return l;
}

// d rad in a straight line over T samples of step dt.
Eigen::MatrixXd line(double d, int T) {
  Eigen::MatrixXd q(T, 1);
  for (int k = 0; k < T; ++k) q(k, 0) = d * k / (T - 1.0);
  return q;
}

// A smooth rest-to-rest move of A rad over D s: A (1 - cos(pi t / D)) / 2.
Eigen::MatrixXd cosine_move(double A, double D, double dt) {
  const int T = static_cast<int>(std::lround(D / dt)) + 1;
  Eigen::MatrixXd q(T, 1);
  for (int k = 0; k < T; ++k) q(k, 0) = A * 0.5 * (1.0 - std::cos(M_PI * k / (T - 1.0)));
  return q;
}

TimingSettings fastest() {
  TimingSettings s;
  s.mode = TimingMode::kFastest;
  return s;
}

TEST(Retiming, OneJointRestToRestIsBangCoastBangWithin1Percent) {
  const RobotModel model = RobotModel::from_urdf_string(test::one_joint_urdf(1.0), "<one>");
  const double d = 2.0, v = 1.0, a = 2.0;  // d >= v^2 / a: d / v + v / a = 2.5 s
  const Retiming r = retime(line(d, 60), 0.01, model, one_joint_limits(v, a), fastest());
  EXPECT_NEAR(r.duration, d / v + v / a, 0.01 * (d / v + v / a));
  EXPECT_GT(r.binding[0], 0.9);  // velocity or acceleration binds nearly everywhere
  EXPECT_NEAR(r.q(r.q.rows() - 1, 0), d, 1e-12);
  EXPECT_EQ(r.q(0, 0), 0.0);
  const LimitsVerdict verdict = limits_verdict(model, one_joint_limits(v, a), r.q, r.dt);
  EXPECT_TRUE(verdict.executable);
  EXPECT_GT(verdict.velocity_ratio[0], 0.99);
}

TEST(Retiming, OneJointShortMoveIsATriangleWithin1Percent) {
  const RobotModel model = RobotModel::from_urdf_string(test::one_joint_urdf(1.0), "<one>");
  const double d = 0.25, a = 2.0;  // d < v^2 / a: 2 sqrt(d / a)
  const Retiming r = retime(line(d, 60), 0.01, model, one_joint_limits(1.0, a), fastest());
  EXPECT_NEAR(r.duration, 2.0 * std::sqrt(d / a), 0.01 * 2.0 * std::sqrt(d / a));
}

TEST(Retiming, APathWithinItsLimitsAtItsOwnPaceKeepsItsClockBitForBit) {
  const RobotModel model = RobotModel::from_urdf_string(test::one_joint_urdf(1.0), "<one>");
  const Eigen::MatrixXd q = cosine_move(0.5, 2.0, 0.01);  // peaks 0.39 rad/s, 0.62 rad/s^2
  const Retiming r = retime(q, 0.01, model, one_joint_limits(1.0, 2.0), TimingSettings{});
  EXPECT_TRUE(r.unchanged);
  EXPECT_EQ(r.dt, 0.01);
  ASSERT_EQ(r.q.rows(), q.rows());
  EXPECT_TRUE(r.q == q);
  EXPECT_DOUBLE_EQ(r.duration, 2.0);
  EXPECT_DOUBLE_EQ(r.slowdown(), 1.0);
  EXPECT_GT(r.pace_binding, 0.99);
}

TEST(Retiming, FollowSlowsOnlyWhereALimitBinds) {
  const RobotModel model = RobotModel::from_urdf_string(test::one_joint_urdf(1.0), "<one>");
  const JointLimits limits = one_joint_limits(1.0, 2.0);
  // Slow at its ends, too fast in the middle: 1 rad in 1.5 s peaks at 1.05 rad/s.
  const Eigen::MatrixXd q = cosine_move(1.0, 1.5, 0.01);
  const Retiming follow = retime(q, 0.01, model, limits, TimingSettings{});
  const Retiming best = retime(q, 0.01, model, limits, fastest());
  EXPECT_FALSE(follow.unchanged);
  EXPECT_GT(follow.duration, 1.5);
  EXPECT_LT(follow.duration, 1.65);  // only the middle is slowed
  EXPECT_GT(follow.pace_binding, 0.3);
  EXPECT_GT(follow.binding[0], 0.05);
  EXPECT_LT(best.duration, follow.duration);
  EXPECT_TRUE(limits_verdict(model, limits, follow.q, follow.dt).executable);
  // The pace never exceeds the demonstrated one.
  for (double t = 0.0; t < follow.duration; t += 0.01) EXPECT_LE(follow.clock.pace(t), 1.0 + 1e-9);
}

TEST(Retiming, RestsBeforeAndAfterAndAPathThatNeverMovesRunWithoutError) {
  const RobotModel model = RobotModel::from_urdf_string(test::one_joint_urdf(1.0), "<one>");
  const JointLimits limits = one_joint_limits(1.0, 2.0);
  const Eigen::MatrixXd moving = line(2.0, 60);
  Eigen::MatrixXd rested(70, 1);
  rested << Eigen::MatrixXd::Zero(5, 1), moving, Eigen::MatrixXd::Constant(5, 1, 2.0);
  const Retiming with_rests = retime(rested, 0.01, model, limits, fastest());
  const Retiming without = retime(moving, 0.01, model, limits, fastest());
  EXPECT_NEAR(with_rests.duration, without.duration, 0.01 * without.duration);
  EXPECT_NO_THROW(retime(rested, 0.01, model, limits, TimingSettings{}));
  const Eigen::MatrixXd still = Eigen::MatrixXd::Constant(30, 1, 0.3);
  for (TimingMode mode : {TimingMode::kFollow, TimingMode::kFastest}) {
    TimingSettings s;
    s.mode = mode;
    const Retiming r = retime(still, 0.01, model, limits, s);
    EXPECT_TRUE(r.unchanged);
    EXPECT_TRUE(r.q == still);
  }
}

TEST(Retiming, TheDeliveredRateIsTheOneAsked) {
  const RobotModel model = RobotModel::from_urdf_string(test::one_joint_urdf(1.0), "<one>");
  TimingSettings s = fastest();
  s.rate = 250.0;
  const Retiming r = retime(line(2.0, 60), 0.01, model, one_joint_limits(1.0, 2.0), s);
  EXPECT_DOUBLE_EQ(r.dt, 1.0 / 250.0);
  EXPECT_EQ(r.q.rows(), static_cast<int>(std::ceil(r.duration * 250.0 - 1e-9)) + 1);
  // Fixed keeps the clock, resampled at the rate when one is asked.
  s.mode = TimingMode::kFixed;
  s.rate = 0.0;
  const Retiming fixed = retime(line(2.0, 60), 0.01, model, one_joint_limits(1.0, 2.0), s);
  EXPECT_TRUE(fixed.unchanged);
  EXPECT_DOUBLE_EQ(fixed.duration, 0.59);
}

TEST(Retiming, AJerkLimitIsKeptByTheSCurveWithin1Percent) {
  const RobotModel model = RobotModel::from_urdf_string(test::one_joint_urdf(1.0), "<one>");
  JointLimits limits = one_joint_limits(1.0, 2.0);
  limits.jerk = Eigen::VectorXd::Constant(1, 10.0);
  const Retiming r = retime(line(2.0, 60), 0.01, model, limits, fastest());
  const LimitsVerdict verdict = limits_verdict(model, limits, r.q, r.dt);
  ASSERT_EQ(verdict.jerk_ratio.size(), 1);
  EXPECT_LE(verdict.jerk_ratio[0], 1.0);
  EXPECT_TRUE(verdict.executable);
  // Bang-coast-bang takes d / v + v / a = 2.5 s; the jerk-limited S-curve (every limit
  // reached: v >= a^2 / j, d >= v^2 / a + v a / j) d / v + v / a + a / j = 2.7 s.
  EXPECT_NEAR(r.time_optimal_duration, 2.5, 0.025);
  EXPECT_NEAR(r.duration, 2.7, 0.027);
  EXPECT_GT(verdict.jerk_ratio[0], 0.95);  // the jerk is used, not avoided by a slow-down
  EXPECT_NEAR(r.q(r.q.rows() - 1, 0), 2.0, 1e-12);
}

TEST(Retiming, AJerkLimitOnAFollowedPathWithRestsKeepsTheRests) {
  // The cosine move at a pace the acceleration limit cannot keep, with rests before and
  // after: the motion is averaged, the rests stay still and keep their time.
  const RobotModel model = RobotModel::from_urdf_string(test::one_joint_urdf(1.0), "<one>");
  JointLimits limits = one_joint_limits(2.0, 2.0);
  limits.jerk = Eigen::VectorXd::Constant(1, 20.0);
  const Eigen::MatrixXd move = cosine_move(1.0, 0.5, 0.01);
  Eigen::MatrixXd q(move.rows() + 40, 1);
  q << Eigen::MatrixXd::Zero(20, 1), move, Eigen::MatrixXd::Constant(20, 1, 1.0);
  const Retiming r = retime(q, 0.01, model, limits, TimingSettings{});
  const LimitsVerdict verdict = limits_verdict(model, limits, r.q, r.dt);
  EXPECT_TRUE(verdict.executable) << verdict.worst_kind << " " << verdict.worst_ratio;
  EXPECT_LE(verdict.jerk_ratio[0], 1.0);
  // At rest for the first 0.19 s and the last, as the path was (to a sample).
  for (Eigen::Index k = 0; r.s[k] < 0.19; ++k) EXPECT_EQ(r.q(k, 0), 0.0);
  EXPECT_NEAR(r.s[19], 0.19, 0.011);
  EXPECT_EQ(r.q(r.q.rows() - 1, 0), 1.0);
  EXPECT_GT(r.duration, r.time_optimal_duration);
}

TEST(Retiming, AGravityTorqueAboveTheEffortAtRestNamesJointLimitAndTime) {
  const RobotModel model = RobotModel::from_urdf_string(test::pendulum_urdf(5.0), "<p>");
  JointLimits limits = one_joint_limits(5.0, 25.0, 5.0);  // gravity needs 9.81 N m at q = 0
  try {
    retime(line(0.5, 40), 0.01, model, limits, TimingSettings{});
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("'swing'"), std::string::npos) << text;
    EXPECT_NE(text.find("torque"), std::string::npos) << text;
    EXPECT_NE(text.find("gravity alone needs 9.81 N m"), std::string::npos) << text;
    EXPECT_NE(text.find("path time 0 s"), std::string::npos) << text;
  }
  // Without the torque constraints the same path is timed.
  TimingSettings no_torque;
  no_torque.torque = false;
  EXPECT_NO_THROW(retime(line(0.5, 40), 0.01, model, limits, no_torque));
}

TEST(Retiming, ATorqueBoundSwingUsesTheEffortAndKeepsIt) {
  // Lifting the pendulum from hanging sideways (q = 0, gravity torque 9.81 N m) with 15 N m:
  // the torque binds, not the generous velocity and acceleration limits.
  const RobotModel model = RobotModel::from_urdf_string(test::pendulum_urdf(15.0), "<p>");
  const JointLimits limits = one_joint_limits(50.0, 500.0, 15.0);
  const Retiming r = retime(line(-1.0, 80), 0.01, model, limits, fastest());
  const LimitsVerdict verdict = limits_verdict(model, limits, r.q, r.dt);
  EXPECT_LE(verdict.torque_ratio[0], 1.0);
  EXPECT_GT(verdict.torque_ratio[0], 0.95);
  EXPECT_LT(verdict.acceleration_ratio[0], 0.5);
}

TEST(Retiming, TorqueConstraintsAgreeWithKdlsRecursiveNewtonEuler) {
  const std::string urdf = test::asset("robots/lwr4.urdf");
  const RobotModel model = RobotModel::from_urdf_file(urdf);
  const test::KdlOracle kdl(urdf, model.base_link(), model.tip_link());
  const int n = model.dof(), T = 30;
  Eigen::MatrixXd q(T, n);
  for (int k = 0; k < T; ++k)
    for (int j = 0; j < n; ++j) q(k, j) = 0.8 * std::sin(0.1 * k * (j + 1) + j);
  const JointPathSpline path(q, 0.05);
  const PathGrid grid = path_grid(path, 0.0, path.length(), 40, Eigen::VectorXd::Ones(n));
  PathConstraints c(41);
  const Eigen::VectorXd effort = model.effort_limits();
  add_torque_constraint(grid, InverseDynamics(model), effort, c);
  double worst = 0.0;
  for (int i = 0; i <= 40; ++i) {
    const double u = 0.7 * std::sin(i), x = 1.0 + 0.5 * std::cos(i);  // s'', s'^2
    const Eigen::VectorXd dq = grid.dq.row(i).transpose(), ddq = grid.ddq.row(i).transpose();
    const Eigen::VectorXd tau =
        kdl.inverse_dynamics(grid.q.row(i).transpose(), dq * std::sqrt(x), dq * u + ddq * x,
                             Eigen::Vector3d(0, 0, -9.81));
    for (int j = 0; j < n; ++j) {
      const double g = effort[j] - c.hi(i, j);
      worst = std::max(worst, std::abs(c.a(i, j) * u + c.b(i, j) * x + g - tau[j]));
    }
  }
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace isoemp
