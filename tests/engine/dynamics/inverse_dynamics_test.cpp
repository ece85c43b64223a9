// Inverse dynamics (RNEA) against orocos-kdl's ChainIdSolver_RNE, and the finite differences.
#include "dynamics/inverse_dynamics.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "common/error.h"
#include "dynamics/joint_rates.h"
#include "support/kdl_oracle.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

class InverseDynamicsVsKdl : public ::testing::TestWithParam<const char*> {};

TEST_P(InverseDynamicsVsKdl, AgreesOnRandomStatesTo1e6) {
  const std::string path = test::asset(std::string("robots/") + GetParam() + ".urdf");
  const RobotModel model = RobotModel::from_urdf_file(path);
  const test::KdlOracle kdl(path, model.base_link(), model.tip_link());
  ASSERT_EQ(kdl.dof(), model.dof());
  const InverseDynamics dynamics(model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0, largest = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q(model.dof()), qd(model.dof()), qdd(model.dof());
    for (int i = 0; i < model.dof(); ++i) {
      const Joint& j = model.joints()[i];
      const double lo = std::max(j.lower, -3.0), hi = std::min(j.upper, 3.0);
      q[i] = lo + (hi - lo) * 0.5 * (unit(rng) + 1.0);
      qd[i] = 3.0 * unit(rng);
      qdd[i] = 10.0 * unit(rng);
    }
    const Eigen::Vector3d g(0, 0, -9.81);
    const Eigen::VectorXd ours = dynamics.torques(q, qd, qdd);
    const Eigen::VectorXd theirs = kdl.inverse_dynamics(q, qd, qdd, g);
    worst = std::max(worst, (ours - theirs).cwiseAbs().maxCoeff());
    largest = std::max(largest, theirs.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-6) << GetParam();
  EXPECT_GT(largest, 1.0) << GetParam();  // the states are not trivial
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, InverseDynamicsVsKdl,
                         ::testing::Values("lwr4", "irb140", "scara", "planar3r"));

TEST(InverseDynamics, PathTorquesAreTheTorqueAlongThePathAtAnyPace) {
  // tau(q, q' s', q'' s'^2 + q' s'') = m s'' + c s'^2 + g for every s' and s''.
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/lwr4.urdf"));
  const InverseDynamics dynamics(model);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n = model.dof();
  Eigen::VectorXd q(n), dq(n), ddq(n), m(n), c(n), g(n);
  for (int trial = 0; trial < 50; ++trial) {
    for (int i = 0; i < n; ++i) q[i] = 2.0 * unit(rng), dq[i] = unit(rng), ddq[i] = 5.0 * unit(rng);
    dynamics.path_torques(q, dq, ddq, m, c, g);
    const double pace = 2.0 * unit(rng), u = 10.0 * unit(rng);
    const Eigen::VectorXd direct = dynamics.torques(q, dq * pace, ddq * pace * pace + dq * u);
    EXPECT_LT((m * u + c * pace * pace + g - direct).cwiseAbs().maxCoeff(),
              1e-9 * (1.0 + direct.cwiseAbs().maxCoeff()));
  }
}

TEST(InverseDynamics, StaticTorqueOfAPendulumIsMassTimesLeverTimesG) {
  // One revolute joint about y, a 2 kg point-like link 0.5 m along x: tau = -m g x (about +y).
  const std::string urdf = R"(<robot name="p"><link name="b"/>
    <link name="l"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link>
    <joint name="j" type="revolute"><parent link="b"/><child link="l"/><axis xyz="0 1 0"/>
      <limit lower="-3" upper="3" velocity="1" effort="100"/></joint></robot>)";
  const RobotModel model = RobotModel::from_urdf_string(urdf, "<string>");
  const InverseDynamics dynamics(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
  // Gravity's moment: r x F = (0.5, 0, 0) x (0, 0, -2 * 9.81) = (0, 9.81, 0); the joint
  // holds the arm with -9.81 N m about y.
  EXPECT_NEAR(dynamics.torques(zero, zero, zero)[0], -9.81, 1e-9);
}

TEST(InverseDynamics, AJointThatMovesNoInertialIsAnError) {
  const std::string urdf = R"(<robot name="p"><link name="b"/><link name="l"/>
    <joint name="j" type="revolute"><parent link="b"/><child link="l"/><axis xyz="0 0 1"/>
      <limit lower="-3" upper="3" velocity="1" effort="10"/></joint></robot>)";
  const RobotModel model = RobotModel::from_urdf_string(urdf, "robot.urdf");
  try {
    InverseDynamics dynamics(model);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("robot.urdf: joint 'j'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("<inertial>"), std::string::npos) << e.what();
  }
}

TEST(JointRates, FiniteDifferencesAreExactForAQuadratic) {
  const double dt = 0.01;
  Eigen::MatrixXd q(50, 2);
  for (int t = 0; t < 50; ++t) {
    const double x = t * dt;
    q(t, 0) = 3.0 * x * x + x;  // qd = 6x + 1, qdd = 6
    q(t, 1) = -x;
  }
  const Eigen::MatrixXd qd = joint_velocities(q, dt);
  const Eigen::MatrixXd qdd = joint_accelerations(q, dt);
  for (int t = 1; t < 49; ++t) {
    EXPECT_NEAR(qd(t, 0), 6.0 * t * dt + 1.0, 1e-9);
    EXPECT_NEAR(qd(t, 1), -1.0, 1e-9);
  }
  for (int t = 0; t < 50; ++t) {
    EXPECT_NEAR(qdd(t, 0), 6.0, 1e-6);
    EXPECT_NEAR(qdd(t, 1), 0.0, 1e-6);
  }
}

// Every entry is its textbook difference, to the bit, at every length (short ones are zero);
// a reused output of another size is resized.
TEST(JointRates, EveryEntryIsItsDifferenceAtEveryLength) {
  const double dt = 0.004;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-2.0, 2.0);
  Eigen::MatrixXd qd(9, 9), qdd(1, 4);
  for (int T : {0, 1, 2, 3, 4, 37}) {
    Eigen::MatrixXd q(T, 3);
    for (Eigen::Index k = 0; k < q.size(); ++k) q.data()[k] = angle(rng);
    joint_velocities(q, dt, qd);
    joint_accelerations(q, dt, qdd);
    ASSERT_EQ(qd.rows(), T);
    ASSERT_EQ(qdd.rows(), T);
    ASSERT_EQ(qd.cols(), 3);
    ASSERT_EQ(qdd.cols(), 3);
    for (int t = 0; t < T; ++t) {
      for (int j = 0; j < 3; ++j) {
        double v = 0.0, a = 0.0;
        if (T >= 2) {
          v = t == 0       ? (q(1, j) - q(0, j)) / dt
              : t == T - 1 ? (q(T - 1, j) - q(T - 2, j)) / dt
                           : (q(t + 1, j) - q(t - 1, j)) / (2.0 * dt);
        }
        if (T >= 3) {
          const int c = std::clamp(t, 1, T - 2);  // the ends repeat their neighbours
          a = (q(c + 1, j) - 2.0 * q(c, j) + q(c - 1, j)) / (dt * dt);
        }
        EXPECT_EQ(qd(t, j), v) << "T " << T << " t " << t << " j " << j;
        EXPECT_EQ(qdd(t, j), a) << "T " << T << " t " << t << " j " << j;
      }
    }
  }
}

}  // namespace
}  // namespace isoemp
