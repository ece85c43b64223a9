#include "kinematics/robot_model.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/error.h"
#include "kinematics/forward_kinematics.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

// base -fixed-> mount -rev-> a -cont-> b -fixed-> c -prism-> d -fixed-> tip, plus an off-chain
// revolute branch from `a` to a shorter leaf `side`.
const char* kMixedChain = R"(<?xml version="1.0"?>
<robot name="mixed">
  <link name="base"/><link name="mount"/><link name="a"/><link name="b"/><link name="c"/>
  <link name="d"/><link name="tip"/><link name="side"/>
  <joint name="f0" type="fixed"><parent link="base"/><child link="mount"/>
    <origin xyz="0 0 0.5" rpy="0 0 1.5707963267948966"/></joint>
  <joint name="r1" type="revolute"><parent link="mount"/><child link="a"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="2" effort="10"/></joint>
  <joint name="c2" type="continuous"><parent link="a"/><child link="b"/>
    <origin xyz="0 0 0.3" rpy="0.3 0 0"/><axis xyz="0 1 1"/></joint>
  <joint name="f3" type="fixed"><parent link="b"/><child link="c"/>
    <origin xyz="0.2 0 0" rpy="0 0.5 0"/></joint>
  <joint name="p4" type="prismatic"><parent link="c"/><child link="d"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.2" velocity="0.5" effort="10"/></joint>
  <joint name="f5" type="fixed"><parent link="d"/><child link="tip"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/></joint>
  <joint name="side_joint" type="revolute"><parent link="a"/><child link="side"/>
    <origin xyz="0 0.1 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="2" effort="10"/></joint>
</robot>)";

TEST(RobotModel, DefaultChainFollowsLongestMovableChainAndIgnoresBranches) {
  const RobotModel model = RobotModel::from_urdf_string(kMixedChain, "mixed");
  EXPECT_EQ(model.base_link(), "base");
  EXPECT_EQ(model.tip_link(), "tip");
  ASSERT_EQ(model.dof(), 3);
  EXPECT_EQ(model.joints()[0].name, "r1");
  EXPECT_EQ(model.joints()[1].type, JointType::kContinuous);
  EXPECT_TRUE(std::isinf(model.joints()[1].upper));
  EXPECT_EQ(model.joints()[2].type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(model.joints()[2].upper, 0.2);
  EXPECT_DOUBLE_EQ(model.joints()[0].velocity, 2.0);
  // Links that ride on the chain: base, mount, a, b, c, d, tip; not `side`.
  std::vector<std::string> names;
  for (const auto& link : model.links()) names.push_back(link.name);
  EXPECT_EQ(names.size(), 7u);
  EXPECT_EQ(std::count(names.begin(), names.end(), "side"), 0);
}

TEST(RobotModel, FixedJointsFoldIntoTheChainLikeKdl) {
  const RobotModel model = RobotModel::from_urdf_string(kMixedChain, "mixed");
  // Same chain by hand: fold f0 into r1, f3 into p4, f5 into the tip offset.
  Eigen::Vector3d q(0.4, -2.0, 0.15);
  const Eigen::Isometry3d T = end_pose(model, q);
  auto rot = [](const Eigen::Vector3d& axis, double angle) {
    return Eigen::Isometry3d(Eigen::AngleAxisd(angle, axis.normalized()));
  };
  auto trans = [](double x, double y, double z) {
    return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
  };
  const Eigen::Isometry3d expected =
      trans(0, 0, 0.5) * rot(Eigen::Vector3d::UnitZ(), M_PI / 2) * trans(0.1, 0, 0) *
      rot(Eigen::Vector3d::UnitZ(), q[0]) * trans(0, 0, 0.3) * rot(Eigen::Vector3d::UnitX(), 0.3) *
      rot(Eigen::Vector3d(0, 1, 1), q[1]) * trans(0.2, 0, 0) * rot(Eigen::Vector3d::UnitY(), 0.5) *
      trans(0, 0, 0.1) * trans(q[2], 0, 0) * trans(0, 0, 0.05);
  EXPECT_LT((T.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(RobotModel, BaseAndTipAreSelectable) {
  const RobotModel model = RobotModel::from_urdf_string(kMixedChain, "mixed", "a", "side");
  EXPECT_EQ(model.dof(), 1);
  EXPECT_EQ(model.joints()[0].name, "side_joint");
  const RobotModel mid = RobotModel::from_urdf_string(kMixedChain, "mixed", "mount", "c");
  EXPECT_EQ(mid.dof(), 2);
}

TEST(RobotModel, ToolFrameFollowsTheTip) {
  RobotModel model = RobotModel::from_urdf_file(test::asset("robots/lwr4.urdf"));
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() = Eigen::Vector3d(0, 0, 0.1);
  model.set_tool(tool);
  const Eigen::Isometry3d T = end_pose(model, Eigen::VectorXd::Zero(7));
  EXPECT_NEAR(T.translation().z(), 1.1785 + 0.1, 1e-12);
}

TEST(RobotModel, ShippedRobotsHaveTheDocumentedChains) {
  struct Expect {
    const char* file;
    int dof;
    const char* base;
    const char* tip;
    Eigen::Vector3d zero_position;
  };
  for (const Expect& e :
       {Expect{"robots/lwr4.urdf", 7, "lwr_base_link", "lwr_7_link", {0, 0, 1.1785}},
        Expect{"robots/irb140.urdf", 6, "base_link", "tool0", {0.515, 0, 0.712}},
        Expect{"robots/scara.urdf", 4, "base_link", "tool0", {0.6, 0, 0.387}},
        Expect{"robots/planar3r.urdf", 3, "base_link", "tool", {1.2, 0, 0}}}) {
    const RobotModel model = RobotModel::from_urdf_file(test::asset(e.file));
    EXPECT_EQ(model.dof(), e.dof) << e.file;
    EXPECT_EQ(model.base_link(), e.base) << e.file;
    EXPECT_EQ(model.tip_link(), e.tip) << e.file;
    const Eigen::Isometry3d T = end_pose(model, Eigen::VectorXd::Zero(e.dof));
    EXPECT_LT((T.translation() - e.zero_position).norm(), 1e-12) << e.file;
    for (const Joint& j : model.joints()) {
      EXPECT_LT(j.lower, j.upper) << e.file << " " << j.name;
      EXPECT_GT(j.velocity, 0.0) << e.file << " " << j.name;
    }
  }
  // tool0 conventions from the facts: IRB 140 z along base +x; SCARA z down.
  const RobotModel irb = RobotModel::from_urdf_file(test::asset("robots/irb140.urdf"));
  const Eigen::Matrix3d R = end_pose(irb, Eigen::VectorXd::Zero(6)).linear();
  EXPECT_LT((R.col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  EXPECT_LT((R.col(0) + Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  const RobotModel scara = RobotModel::from_urdf_file(test::asset("robots/scara.urdf"));
  EXPECT_LT((end_pose(scara, Eigen::VectorXd::Zero(4)).linear() -
             Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix())
                .norm(),
            1e-12);
}

void expect_error(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no error, expected one containing: " << fragment;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(RobotModel, BadInputGivesClearErrors) {
  expect_error([] { RobotModel::from_urdf_file("/nonexistent/robot.urdf"); },
               "/nonexistent/robot.urdf: cannot open URDF file");
  expect_error([] { RobotModel::from_urdf_string("<robot name='x'><link", "bad.urdf"); },
               "bad.urdf: not a valid URDF");
  expect_error([] { RobotModel::from_urdf_string(kMixedChain, "m.urdf", "", "nowhere"); },
               "m.urdf: unknown link 'nowhere'");
  expect_error([] { RobotModel::from_urdf_string(kMixedChain, "m.urdf", "d", "a"); },
               "is not an ancestor");
  const char* branching = R"(<robot name="fork"><link name="b"/><link name="l"/><link name="r"/>
    <joint name="jl" type="continuous"><parent link="b"/><child link="l"/><axis xyz="0 0 1"/></joint>
    <joint name="jr" type="continuous"><parent link="b"/><child link="r"/><axis xyz="0 0 1"/></joint>
    </robot>)";
  expect_error([&] { RobotModel::from_urdf_string(branching, "fork.urdf"); }, "branching tree");
  const char* rigid = R"(<robot name="rigid"><link name="b"/><link name="c"/>
    <joint name="f" type="fixed"><parent link="b"/><child link="c"/></joint></robot>)";
  expect_error([&] { RobotModel::from_urdf_string(rigid, "rigid.urdf"); }, "no movable joint");
  const RobotModel model = RobotModel::from_urdf_string(kMixedChain, "m.urdf");
  expect_error([&] { model.check_configuration(Eigen::VectorXd::Zero(2), "--q"); },
               "--q: expected 3 joint values");
  expect_error([&] { model.check_configuration(Eigen::Vector3d(0, NAN, 0), "--q"); }, "not finite");
}

}  // namespace
}  // namespace isoemp
