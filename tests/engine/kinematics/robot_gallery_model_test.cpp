// A vendor-style description (tests/support/robot_gallery): branching gripper, mimic joint,
// package:// paths, named materials; against KDL.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "common/error.h"
#include "ik/ik_solver.h"
#include "ik/random_configuration.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/geometric_jacobian.h"
#include "kinematics/robot_model.h"
#include "support/kdl_oracle.h"
#include "support/robot_gallery.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

namespace fs = std::filesystem;

const test::Gallery& gallery() {
  static const test::Gallery g = test::write_gallery(test::temp_path("gallery_ws"));
  return g;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(RobotGallery, BranchingTreeWithoutTipListsTheLeavesWithTheirChainLengths) {
  const std::string what = error_of([] { RobotModel::from_urdf_file(gallery().urdf); });
  EXPECT_NE(what.find("branching tree"), std::string::npos) << what;
  EXPECT_NE(what.find("left_finger (5)"), std::string::npos) << what;
  EXPECT_NE(what.find("right_finger (5)"), std::string::npos) << what;
  EXPECT_NE(what.find("gallery_tcp (4)"), std::string::npos) << what;
  EXPECT_EQ(what.find('\n'), std::string::npos);
}

TEST(RobotGallery, MimicJointFollowsItsSourceAndIsNoFreeJoint) {
  const RobotModel model = RobotModel::from_urdf_file(gallery().urdf, "", "right_finger");
  ASSERT_EQ(model.dof(), 5);  // joint1..4 and the finger, driven by finger_joint1's value
  const Joint& finger = model.joints().back();
  EXPECT_EQ(finger.name, "finger_joint2");
  EXPECT_EQ(finger.mimics, "finger_joint1");
  EXPECT_DOUBLE_EQ(finger.multiplier, 0.5);
  EXPECT_DOUBLE_EQ(finger.upper, 0.04);
  // KDL knows no mimic: it gets the joint's own value, 0.5 * q + 0.002.
  const test::KdlOracle kdl(gallery().urdf, "base_link", "right_finger");
  ASSERT_EQ(kdl.dof(), 5);
  std::mt19937_64 rng(3);
  KinematicsWorkspace ws(model);
  Eigen::VectorXd q(5);
  Jacobian J, numeric(6, 5);
  for (int i = 0; i < 50; ++i) {
    random_configuration(model, rng, q);
    forward_kinematics(model, q, ws);
    Eigen::VectorXd q_kdl = q;
    q_kdl[4] = 0.5 * q[4] + 0.002;
    EXPECT_LT((ws.end.matrix() - kdl.tip_pose(q_kdl).matrix()).cwiseAbs().maxCoeff(), 1e-9);
  }
  // The Jacobian column of the finger is the mimic's motion per unit of its source.
  geometric_jacobian(model, ws, J);
  const double h = 1e-7;
  for (int k = 0; k < 5; ++k) {
    Eigen::VectorXd qh = q;
    qh[k] += h;
    numeric.col(k).head<3>() =
        (end_pose(model, qh).translation() - end_pose(model, q).translation()) / h;
  }
  EXPECT_LT((J.topRows<3>() - numeric.topRows<3>()).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_NEAR(J.col(4).head<3>().norm(), 0.5, 1e-9);  // slides at half the rate
  // KDL's solvers get the multiplier too: they reach a pose our FK made.
  IkOptions options;
  options.mode = IkMode::kPose;  // the full pose: the finger's value is determined
  options.tolerance = 1e-6;
  const auto lma = make_ik_solver(IkMethod::kKdlLma, model, options);
  // Started near the answer but with the finger far from it: a chain without the multiplier
  // would end 0.5 * 0.03 m off in our FK.
  q << 0.4, 0.6, 0.9, -0.3, 0.035;
  Eigen::VectorXd seed = q + Eigen::VectorXd::Constant(5, 0.05);
  seed[4] = 0.005;
  const IkResult r = lma->solve(end_pose(model, q), seed);
  EXPECT_LT((end_pose(model, r.q).translation() - end_pose(model, q).translation()).norm(), 1e-4)
      << r.q.transpose();
  EXPECT_NEAR(r.q[4], 0.035, 1e-4);
}

TEST(RobotGallery, ChainToTheTcpMatchesKdl) {
  const RobotModel model = RobotModel::from_urdf_file(gallery().urdf, "", "gallery_tcp");
  ASSERT_EQ(model.dof(), 4);
  const test::KdlOracle kdl(gallery().urdf, "base_link", "gallery_tcp");
  std::mt19937_64 rng(5);
  Eigen::VectorXd q(4);
  for (int i = 0; i < 50; ++i) {
    random_configuration(model, rng, q);
    EXPECT_LT((end_pose(model, q).matrix() - kdl.tip_pose(q).matrix()).cwiseAbs().maxCoeff(), 1e-9);
  }
  // The gripper rides on joint 4 through the fixed hand; the fingers are off this chain.
  std::vector<std::string> names;
  for (const ChainLink& l : model.links()) names.push_back(l.name);
  EXPECT_EQ(names, (std::vector<std::string>{"base_link", "link1", "link2", "link3", "link4",
                                             "hand", "gallery_tcp"}));
}

TEST(RobotGallery, MaterialsInlineOrNamedWinElseNone) {
  const RobotModel model = RobotModel::from_urdf_file(gallery().urdf, "", "right_finger");
  std::map<std::string, const LinkShape*> visual;
  for (const ChainLink& l : model.links()) {
    if (!l.visuals.empty()) visual[l.name] = &l.visuals.front();
  }
  ASSERT_TRUE(visual.count("base_link") && visual.count("link3") && visual.count("link4"));
  EXPECT_TRUE(visual["base_link"]->has_material);  // named at robot level
  EXPECT_TRUE(visual["base_link"]->rgba.isApprox(Eigen::Vector4d(0.25, 0.25, 0.3, 1), 1e-6));
  EXPECT_TRUE(visual["link2"]->has_material);  // inline
  EXPECT_TRUE(visual["link2"]->rgba.isApprox(Eigen::Vector4d(0.9, 0.9, 0.92, 1), 1e-6));
  EXPECT_TRUE(visual["right_finger"]->has_material);
  EXPECT_FALSE(visual["link3"]->has_material);  // the mesh's own colour will show
  EXPECT_FALSE(visual["link4"]->has_material);  // neutral grey
  EXPECT_TRUE(visual["link4"]->rgba.isApprox(Eigen::Vector4d(0.7, 0.7, 0.7, 1), 1e-6));
  // A name with no colour anywhere, or a texture only: no colour (not urdfdom's black).
  const std::string urdf = test::write_temp_file(
      "nameonly.urdf",
      "<robot name=\"r\"><link name=\"a\"><visual><geometry><box size=\"1 1 1\"/></geometry>"
      "<material name=\"nowhere\"/></visual></link><link name=\"b\"><visual><geometry><box "
      "size=\"1 1 1\"/></geometry><material name=\"tex\"><texture filename=\"t.png\"/>"
      "</material></visual></link><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/>"
      "<child link=\"b\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
      "</joint></robot>");
  const RobotModel r = RobotModel::from_urdf_file(urdf);
  for (const ChainLink& l : r.links()) {
    ASSERT_EQ(l.visuals.size(), 1u);
    EXPECT_FALSE(l.visuals[0].has_material) << l.name;
  }
}

TEST(RobotGallery, MimicNamingAMissingJointIsOneLineNamingBoth) {
  std::ifstream in(gallery().urdf);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("<mimic joint=\"finger_joint1\""), 28, "<mimic joint=\"finger_jointX\"");
  const std::string path = (fs::path(gallery().package_dir) / "urdf" / "bad_mimic.urdf").string();
  std::ofstream(path) << text;
  const std::string what = error_of([&] { RobotModel::from_urdf_file(path, "", "gallery_tcp"); });
  EXPECT_NE(what.find(path), std::string::npos) << what;
  EXPECT_NE(what.find("'finger_joint2' mimics joint 'finger_jointX'"), std::string::npos) << what;
}

TEST(RobotGallery, MimicOfAJointOnTheSameChainIsRefused) {
  const std::string urdf = test::write_temp_file(
      "same_chain_mimic.urdf",
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis "
      "xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
      "<joint name=\"j2\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/><origin "
      "xyz=\"1 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
      "velocity=\"1\"/><mimic joint=\"j1\"/></joint></robot>");
  const std::string what = error_of([&] { RobotModel::from_urdf_file(urdf); });
  EXPECT_NE(what.find("'j2' mimics joint 'j1' on the same chain"), std::string::npos) << what;
}

// package:// as ROS resolves it.
class PackagePaths : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("ROS_PACKAGE_PATH");
    unsetenv("AMENT_PREFIX_PATH");
  }
  static std::string urdf_with(const std::string& uri, const std::string& where) {
    const std::string path = where + "/probe.urdf";
    fs::create_directories(where);
    std::ofstream(path) << "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"><visual>"
                           "<geometry><mesh filename=\""
                        << uri
                        << "\"/></geometry></visual></link><joint name=\"j\" type=\"continuous\">"
                           "<parent link=\"a\"/><child link=\"b\"/></joint></robot>";
    return path;
  }
  static std::string mesh_of(const std::string& urdf) {
    return RobotModel::from_urdf_file(urdf).links().back().visuals.at(0).mesh;
  }
};

TEST_F(PackagePaths, RosPackagePathFindsThePackageByItsManifestName) {
  const std::string ws = test::temp_path("gallery_ws");
  gallery();
  const std::string elsewhere = test::temp_path("pp_elsewhere");
  const std::string urdf =
      urdf_with("package://gallery_description/meshes/visual/link1.dae", elsewhere);
  setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + ws + "/src/").c_str(), 1);
  EXPECT_EQ(mesh_of(urdf), gallery().package_dir + "/meshes/visual/link1.dae");
  // A folder named as the package needs no manifest.
  const std::string named = test::temp_path("pp_named");
  fs::create_directories(named + "/tools/other_description/meshes");
  std::ofstream(named + "/tools/other_description/meshes/m.stl") << "solid\nendsolid\n";
  setenv("ROS_PACKAGE_PATH", named.c_str(), 1);
  EXPECT_EQ(mesh_of(urdf_with("package://other_description/meshes/m.stl", elsewhere)),
            named + "/tools/other_description/meshes/m.stl");
}

TEST_F(PackagePaths, AmentPrefixPathShare) {
  const std::string prefix = test::temp_path("pp_install");
  fs::create_directories(prefix + "/share/ament_description/meshes");
  std::ofstream(prefix + "/share/ament_description/meshes/m.stl") << "solid\nendsolid\n";
  setenv("AMENT_PREFIX_PATH", ("/opt/nothing:" + prefix).c_str(), 1);
  EXPECT_EQ(mesh_of(urdf_with("package://ament_description/meshes/m.stl",
                              test::temp_path("pp_elsewhere"))),
            prefix + "/share/ament_description/meshes/m.stl");
}

TEST_F(PackagePaths, TheUrdfsOwnFoldersUpwardForACopiedDescription) {
  // gallery_pkg is not named gallery_description, and nothing is on any path.
  EXPECT_EQ(mesh_of(urdf_with("package://gallery_description/meshes/visual/hand.dae",
                              gallery().package_dir + "/urdf/nested")),
            gallery().package_dir + "/meshes/visual/hand.dae");
}

TEST_F(PackagePaths, FileUrisAndRelativePaths) {
  const std::string dae = gallery().package_dir + "/meshes/visual/link2.dae";
  EXPECT_EQ(mesh_of(urdf_with("file://" + dae, test::temp_path("pp_elsewhere"))), dae);
  EXPECT_EQ(mesh_of(urdf_with("../meshes/visual/link2.dae", gallery().package_dir + "/urdf")), dae);
}

TEST_F(PackagePaths, AMissingMeshIsOneErrorNamingTheUriAndThePlacesSearched) {
  const std::string ws = test::temp_path("gallery_ws");
  gallery();
  setenv("ROS_PACKAGE_PATH", (ws + "/src").c_str(), 1);
  setenv("AMENT_PREFIX_PATH", "/opt/ament_here", 1);
  const std::string urdf = urdf_with("package://gallery_description/meshes/visual/nothere.dae",
                                     test::temp_path("pp_missing"));
  const std::string what = error_of([&] { RobotModel::from_urdf_file(urdf); });
  EXPECT_NE(what.find(urdf), std::string::npos) << what;
  EXPECT_NE(what.find("'package://gallery_description/meshes/visual/nothere.dae' not found"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find(gallery().package_dir + "/meshes/visual/nothere.dae"), std::string::npos)
      << what;
  EXPECT_NE(what.find("/opt/ament_here/share/gallery_description/meshes/visual/nothere.dae"),
            std::string::npos)
      << what;
  EXPECT_EQ(what.find('\n'), std::string::npos);
  const std::string file = urdf_with("file:///no/such/mesh.stl", test::temp_path("pp_missing2"));
  EXPECT_NE(error_of([&] {
              RobotModel::from_urdf_file(file);
            }).find("'file:///no/such/mesh.stl' not found; searched /no/such/mesh.stl"),
            std::string::npos);
}

// A revolute mimic on the chain (its source on a side branch) turns by multiplier * q +
// offset, in FK's fast path for principal axes as in the general one: the same arm with the
// joint free, at the mimic's angle, ends in the same pose.
std::string two_link_urdf(const std::string& axis, bool mimic, double offset = 0.0) {
  const std::string joint2 = mimic ? R"(<mimic joint="source" multiplier="0.5" offset=")" +
                                         std::to_string(offset) + R"("/>)"
                                   : std::string();
  return R"(<robot name="m"><link name="base"/><link name="l1"/><link name="l2"/><link name="side"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="source" type="revolute"><parent link="base"/><child link="side"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.4 0 0"/>
    <axis xyz=")" +
         axis + R"("/><limit lower="-3" upper="3" effort="1" velocity="1"/>)" + joint2 +
         R"(</joint></robot>)";
}

TEST(RobotGallery, RevoluteMimicTurnsByItsMultiplierInEveryFkPath) {
  for (const double offset : {0.0, 0.1}) {
    for (const std::string axis : {"0 1 0", "0 -1 0", "0.6 0.8 0"}) {  // fast path, then general
      const RobotModel mimic = RobotModel::from_urdf_file(
          test::write_temp_file("mimic.urdf", two_link_urdf(axis, true, offset)), "base", "l2");
      const RobotModel free = RobotModel::from_urdf_file(
          test::write_temp_file("free.urdf", two_link_urdf(axis, false)), "base", "l2");
      ASSERT_EQ(mimic.dof(), 2);
      for (const double q2 : {-1.2, 0.3, 2.0}) {
        const Eigen::Vector2d q(0.7, q2), q_free(0.7, 0.5 * q2 + offset);
        EXPECT_LT(
            (end_pose(mimic, q).matrix() - end_pose(free, q_free).matrix()).cwiseAbs().maxCoeff(),
            1e-12)
            << axis << " offset " << offset << " q2 = " << q2;
      }
    }
  }
}

}  // namespace
}  // namespace isoemp
