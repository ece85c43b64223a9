#include "kinematics/forward_kinematics.h"

#include <cstring>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "ik/random_configuration.h"
#include "kinematics/robot_model.h"
#include "support/kdl_oracle.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

class ShippedRobot : public ::testing::TestWithParam<const char*> {};

// orocos-kdl through kdl_parser reads the same URDF independently of our loader.
TEST_P(ShippedRobot, MatchesKdlOn200RandomConfigurations) {
  const std::string path = test::asset(std::string("robots/") + GetParam() + ".urdf");
  const RobotModel model = RobotModel::from_urdf_file(path);
  const test::KdlOracle kdl(path, model.base_link(), model.tip_link());
  ASSERT_EQ(kdl.dof(), model.dof());
  std::mt19937_64 rng(42);
  KinematicsWorkspace ws(model);
  Eigen::VectorXd q(model.dof());
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    random_configuration(model, rng, q);
    forward_kinematics(model, q, ws);
    worst = std::max(worst, (ws.end.matrix() - kdl.tip_pose(q).matrix()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9);
}

TEST_P(ShippedRobot, LinkFramesMatchEndFrameAndKdlSubchains) {
  const std::string path = test::asset(std::string("robots/") + GetParam() + ".urdf");
  const RobotModel model = RobotModel::from_urdf_file(path);
  std::mt19937_64 rng(7);
  KinematicsWorkspace ws(model);
  Eigen::VectorXd q(model.dof());
  random_configuration(model, rng, q);
  forward_kinematics(model, q, ws);
  for (const ChainLink& link : model.links()) {
    if (link.joint < 0) continue;  // rigid with the base: no sub-chain to compare
    // The sub-chain base -> link, evaluated by KDL with the joints that lie on it.
    const RobotModel sub = RobotModel::from_urdf_file(path, model.base_link(), link.name);
    const test::KdlOracle kdl(path, model.base_link(), link.name);
    const Eigen::VectorXd q_sub = q.head(sub.dof());
    EXPECT_LT((link_pose(ws, link).matrix() - kdl.tip_pose(q_sub).matrix()).cwiseAbs().maxCoeff(),
              1e-9)
        << link.name;
  }
  const ChainLink& tip = model.links().back();
  EXPECT_LT((link_pose(ws, tip).matrix() - ws.end.matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

// Origins translated along one axis take R's column times a number instead of R t: the same
// bits, since the terms skipped are exact zeros.
TEST(ForwardKinematics, OriginsAlongOneAxisGiveTheBitsOfTheFullProduct) {
  const char* origins[] = {"0 0 0.3", "0.1 0 0", "0 -0.2 0", "0.1 0 0.2", "0 0 0", "0 0.05 0"};
  std::string urdf = "<robot name=\"axes\"><link name=\"l0\"/>";
  for (int i = 0; i < 6; ++i) {
    const std::string parent = "l" + std::to_string(i), child = "l" + std::to_string(i + 1);
    urdf += "<link name=\"" + child + "\"/><joint name=\"j" + std::to_string(i) +
            "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child +
            "\"/><origin xyz=\"" + origins[i] + "\" rpy=\"0 0 " + std::to_string(0.1 * i) +
            "\"/><axis xyz=\"" + (i % 2 ? "0 1 0" : "0 0 1") +
            "\"/><limit lower=\"-3\" upper=\"3\" velocity=\"1\" effort=\"1\"/></joint>";
  }
  const RobotModel model = RobotModel::from_urdf_string(urdf + "</robot>", "axes.urdf");
  const int expected_axis[] = {2, 0, 1, -1, 2, 1};  // zero: z, its column times 0
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(model.joints()[i].origin_shortcuts.translation_axis, expected_axis[i]) << i;
  const RobotModel lwr4 = RobotModel::from_urdf_file(test::asset("robots/lwr4.urdf"));
  for (const Joint& joint : lwr4.joints())
    EXPECT_EQ(joint.origin_shortcuts.translation_axis, 2) << joint.name;
  EXPECT_TRUE(lwr4.end_offset_shortcuts().is_translation);
  RobotModel tooled = model;  // an end offset with a rotation and a general translation
  tooled.set_tool(Eigen::Translation3d(0.05, 0.0, 0.1) *
                  Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  EXPECT_FALSE(tooled.end_offset_shortcuts().is_translation);
  EXPECT_EQ(tooled.end_offset_shortcuts().translation_axis, -1);

  std::mt19937_64 rng(11);
  const RobotModel* models[] = {&model, &lwr4, &tooled};
  for (const RobotModel* m : models) {
    KinematicsWorkspace ws(*m);
    Eigen::VectorXd q(m->dof());
    for (int trial = 0; trial < 50; ++trial) {
      random_configuration(*m, rng, q);
      forward_kinematics(*m, q, ws);
      for (int i = 1; i < m->dof(); ++i) {
        const Eigen::Isometry3d& before = ws.joint_frames[i - 1];
        const Eigen::Vector3d p =
            before.translation() + before.linear() * m->joints()[i].origin.translation();
        EXPECT_EQ(std::memcmp(p.data(), ws.joint_frames[i].translation().data(), sizeof p), 0)
            << "joint " << i;
      }
      const Eigen::Isometry3d& last = ws.joint_frames.back();
      const Eigen::Isometry3d& end = m->end_offset();
      const Eigen::Vector3d p = last.translation() + last.linear() * end.translation();
      EXPECT_EQ(std::memcmp(p.data(), ws.end.translation().data(), sizeof p), 0);
      EXPECT_TRUE(ws.end.linear() == (last.linear() * end.linear()).eval());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, ShippedRobot,
                         ::testing::Values("lwr4", "irb140", "scara", "planar3r"));

}  // namespace
}  // namespace isoemp
