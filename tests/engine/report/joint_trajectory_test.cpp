#include "report/joint_trajectory.h"

#include <cmath>
#include <cstdlib>
#include <random>

#include <gtest/gtest.h>

#include "common/error.h"
#include "dynamics/joint_rates.h"
#include "report/ros_joint_trajectory.h"

namespace isoemp {
namespace {

Eigen::MatrixXd wave(int T, double dt) {
  Eigen::MatrixXd q(T, 2);
  for (int t = 0; t < T; ++t) q.row(t) << std::sin(t * dt), 0.5 * t * dt;
  return q;
}

TEST(JointTrajectory, RatesAreTheLimitsFiniteDifferences) {
  const Eigen::MatrixXd q = wave(50, 0.01);
  const JointTrajectory j = make_joint_trajectory({"a", "b"}, {true, false}, q, 0.01);
  EXPECT_EQ(j.positions, q);
  EXPECT_EQ(j.velocities, joint_velocities(q, 0.01));
  EXPECT_EQ(j.accelerations, joint_accelerations(q, 0.01));
  EXPECT_DOUBLE_EQ(j.time_from_start[49], 0.49);
}

TEST(JointTrajectory, ResamplingKeepsTheEndsAndTheControllerStep) {
  const Eigen::MatrixXd q = wave(50, 0.01);  // 0.49 s
  const JointTrajectory j = make_joint_trajectory({"a", "b"}, {true, false}, q, 0.01);
  const JointTrajectory r = resample_joint_trajectory(j, 250.0);
  // 0.49 s at 4 ms: ticks 0 .. 123, the last (0.492 s) holding the end point.
  ASSERT_EQ(r.positions.rows(), 124);
  EXPECT_DOUBLE_EQ(r.dt, 0.004);
  EXPECT_EQ(r.positions.row(0), q.row(0));
  EXPECT_EQ(r.positions.row(123), q.row(49));
  EXPECT_EQ(r.velocities, joint_velocities(r.positions, 0.004));
  // The linear joint is reproduced exactly by the cubic through FD velocities; the sine
  // closely.
  for (int k = 0; k < 123; ++k) {
    EXPECT_NEAR(r.positions(k, 1), 0.5 * k * 0.004, 1e-12) << k;
    EXPECT_NEAR(r.positions(k, 0), std::sin(k * 0.004), 1e-5) << k;
  }
  // At the original rate every sample comes back.
  const JointTrajectory same = resample_joint_trajectory(j, 100.0);
  ASSERT_EQ(same.positions.rows(), 50);
  EXPECT_TRUE(same.positions.isApprox(q, 1e-12));
  EXPECT_THROW(resample_joint_trajectory(j, 0.0), Error);
  EXPECT_THROW(resample_joint_trajectory(j, -5.0), Error);
}

TEST(RosJointTrajectory, FloatsAsPythonAndPyYamlWriteThem) {
  EXPECT_EQ(yaml_float(0.0), "0.0");
  EXPECT_EQ(yaml_float(1.5), "1.5");
  EXPECT_EQ(yaml_float(-2.0), "-2.0");
  EXPECT_EQ(yaml_float(100.0), "100.0");
  EXPECT_EQ(yaml_float(0.1), "0.1");
  EXPECT_EQ(yaml_float(1e-5), "1.0e-05");
  EXPECT_EQ(yaml_float(1.25e-7), "1.25e-07");
  EXPECT_EQ(yaml_float(1e16), "1.0e+16");
  EXPECT_EQ(yaml_float(0.0001), "0.0001");
  EXPECT_EQ(yaml_float(0.42513687218733387), "0.42513687218733387");
  EXPECT_EQ(std::strtod(yaml_float(1.0 / 3.0).c_str(), nullptr), 1.0 / 3.0);
  EXPECT_EQ(yaml_float(-3.0e-300), "-3.0e-300");
  EXPECT_EQ(yaml_float(123456789012345.6), "123456789012345.6");
}

TEST(RosJointTrajectory, EveryFloatReadsBackAndHasAPoint) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 100000; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    const std::string text = yaml_float(v);
    ASSERT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    ASSERT_NE(text.find('.'), std::string::npos) << text;
    ASSERT_LE(text.size(), 25u) << text;
  }
}

TEST(RosJointTrajectory, MessageLayout) {
  Eigen::MatrixXd q(3, 2);
  q << 0, 1, 0.5, 1, 1.5, 1;
  const std::string yaml =
      ros_joint_trajectory_yaml(make_joint_trajectory({"j1", "j2"}, {true, true}, q, 1.25));
  const std::string first =
      "header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: ''\n"
      "joint_names:\n- j1\n- j2\npoints:\n"
      "- positions:\n  - 0.0\n  - 1.0\n  velocities:\n  - 0.4\n  - 0.0\n"
      "  accelerations:\n  - 0.32\n  - 0.0\n  effort: []\n"
      "  time_from_start:\n    sec: 0\n    nanosec: 0\n";
  EXPECT_EQ(yaml.substr(0, first.size()), first);
  EXPECT_NE(yaml.find("  time_from_start:\n    sec: 2\n    nanosec: 500000000\n"),
            std::string::npos)
      << yaml;
  EXPECT_EQ(yaml.find("---"), std::string::npos);
}

}  // namespace
}  // namespace isoemp
