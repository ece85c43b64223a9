#include "kinematics/forward_kinematics.h"

#include <random>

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

INSTANTIATE_TEST_SUITE_P(Robots, ShippedRobot,
                         ::testing::Values("lwr4", "irb140", "scara", "planar3r"));

}  // namespace
}  // namespace isoemp
