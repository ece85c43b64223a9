// The Bullet replay: a slow path within the limits is tracked, one beyond the efforts is not.
#include "dynamics/dynamics_replay.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/error.h"
#include "dynamics/limits_verdict.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

// A smooth 3 s motion of every joint around a bent pose, sampled at 120 Hz.
Eigen::MatrixXd slow_path(const RobotModel& model, double amplitude, double dt) {
  const int T = 361;
  Eigen::MatrixXd q(T, model.dof());
  for (int t = 0; t < T; ++t) {
    const double phase = 0.5 * (1.0 - std::cos(M_PI * t * dt / 3.0));
    for (int i = 0; i < model.dof(); ++i) {
      const Joint& j = model.joints()[i];
      const double mid = std::isfinite(j.lower) ? 0.5 * (j.lower + j.upper) : 0.0;
      const double span = std::isfinite(j.lower) ? 0.5 * (j.upper - j.lower) : 1.0;
      q(t, i) = mid + 0.3 * span + amplitude * span * phase;
    }
  }
  return q;
}

TEST(DynamicsReplay, ASlowPathWithinTheLimitsTracksWithinOneMillimetre) {
  for (const char* robot : {"lwr4", "irb140", "scara"}) {
    const RobotModel model =
        RobotModel::from_urdf_file(test::asset(std::string("robots/") + robot + ".urdf"));
    const double dt = 1.0 / 120.0;
    const Eigen::MatrixXd q = slow_path(model, 0.2, dt);
    const JointLimits limits = joint_limits(model, {}, "limits");
    ASSERT_TRUE(limits_verdict(model, limits, q, dt).executable) << robot;
    const DynamicsReplay r = replay_dynamics(model, limits.effort, q, dt);
    EXPECT_EQ(r.t.size(), 3001) << robot;
    EXPECT_LT(r.max_error, 1e-3) << robot;
    EXPECT_EQ(r.saturated_steps, 0) << robot;
    EXPECT_LT(r.peak_torque_ratio, 1.0) << robot;
    // The executed end effector starts where the path does.
    EXPECT_LT(r.distance[0], 1e-9) << robot;
  }
}

TEST(DynamicsReplay, BulletsModelMatchesOurInverseDynamicsWithoutFeedback) {
  // Feed-forward only (no PD): a pose held for 1 s stays put only if Bullet's multibody has
  // the masses, centres and axes our inverse dynamics assumes.
  for (const char* robot : {"lwr4", "irb140", "scara", "planar3r"}) {
    const RobotModel model =
        RobotModel::from_urdf_file(test::asset(std::string("robots/") + robot + ".urdf"));
    const double dt = 0.01;
    const Eigen::MatrixXd q = slow_path(model, 0.0, dt).topRows(101);
    ReplaySettings open_loop;
    open_loop.natural_frequency = 0.0;
    const DynamicsReplay r = replay_dynamics(model, {}, q, dt, open_loop);
    EXPECT_LT(r.max_error, 1e-4) << robot;
  }
}

TEST(DynamicsReplay, APathThatNeedsMoreTorqueThanTheEffortSaturatesAndMisses) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/lwr4.urdf"));
  const double dt = 1.0 / 120.0;
  const Eigen::MatrixXd q = slow_path(model, 0.2, dt);
  // A twentieth of the efforts cannot even hold the arm against gravity.
  const Eigen::VectorXd weak = 0.05 * model.effort_limits();
  const DynamicsReplay r = replay_dynamics(model, weak, q, dt);
  EXPECT_GT(r.peak_torque_ratio, 1.0);
  EXPECT_GT(r.saturated_steps, 100);
  EXPECT_GT(r.max_error, 0.05);
  for (Eigen::Index k = 0; k < r.tau.rows(); ++k) {
    EXPECT_LE(r.tau.row(k).cwiseAbs().transpose().cwiseQuotient(weak).maxCoeff(), 1.0 + 1e-12);
  }
}

TEST(DynamicsReplay, CsvHasTheDocumentedColumns) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/planar3r.urdf"));
  const double dt = 0.01;
  const Eigen::MatrixXd q = slow_path(model, 0.1, dt).topRows(11);
  const DynamicsReplay r = replay_dynamics(model, {}, q, dt);
  const std::string csv = dynamics_csv(model, r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,q_sim_joint_1,q_sim_joint_2,q_sim_joint_3,tau_joint_1,tau_joint_2,tau_joint_3,x,y,"
            "z,distance");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 101);
  EXPECT_NE(replay_line(model, r).find("dynamics: mean/max end-effector tracking error"),
            std::string::npos);
}

TEST(JointLimitsSettings, ScalesRulesAndErrors) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/lwr4.urdf"));
  LimitSettings s;
  JointLimits l = joint_limits(model, s, "x.json: limits");
  EXPECT_DOUBLE_EQ(l.velocity[0], 1.9199);
  EXPECT_DOUBLE_EQ(l.acceleration[0], 5.0 * 1.9199);  // the stated rule
  EXPECT_DOUBLE_EQ(l.effort[0], 176.0);
  s.velocity_scale = 0.5;
  s.effort_scale = 0.25;
  s.acceleration = {4.0};
  l = joint_limits(model, s, "x.json: limits");
  EXPECT_DOUBLE_EQ(l.velocity[0], 0.5 * 1.9199);
  EXPECT_DOUBLE_EQ(l.effort[0], 44.0);
  EXPECT_DOUBLE_EQ(l.acceleration[6], 4.0);
  s.acceleration = {1, 2, 3};
  try {
    joint_limits(model, s, "x.json: limits");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.json: limits.acceleration: expected one number or 7"),
              std::string::npos)
        << e.what();
  }
  s.enabled = false;  // a disabled block's values are checked all the same
  EXPECT_THROW(joint_limits(model, s, "x"), Error);
  s.acceleration = {4.0};
  EXPECT_TRUE(joint_limits(model, s, "x").empty());
  // An effort of 0 in the URDF names the joint and the attribute.
  const std::string urdf = R"(<robot name="p"><link name="b"/><link name="l"/>
    <joint name="j" type="revolute"><parent link="b"/><child link="l"/><axis xyz="0 0 1"/>
      <limit lower="-3" upper="3" velocity="1" effort="0"/></joint></robot>)";
  const RobotModel zero = RobotModel::from_urdf_string(urdf, "robot.urdf");
  try {
    joint_limits(zero, {}, "x");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("robot.urdf: joint 'j': <limit effort>"),
              std::string::npos)
        << e.what();
  }
}

TEST(LimitsVerdict, NamesTheWorstJointAndRatio) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/planar3r.urdf"));
  const double dt = 0.01;
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(100, 3);
  for (int t = 0; t < 100; ++t) q(t, 1) = 5.0 * t * dt;  // 5 rad/s against 2
  const LimitsVerdict v = limits_verdict(model, joint_limits(model, {}, "limits"), q, dt);
  EXPECT_FALSE(v.executable);
  EXPECT_NEAR(v.velocity_ratio[1], 2.5, 1e-9);
  EXPECT_NEAR(v.velocity_ratio[0], 0.0, 1e-12);
  EXPECT_EQ(v.worst_joint, 1);
  EXPECT_EQ(verdict_text(model, v), "exceeds limits: joint_2 velocity 2.5x");
  EXPECT_EQ(v.torque_ratio.size(), 3);
}

}  // namespace
}  // namespace isoemp
