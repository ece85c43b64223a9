// A vendor-style robot (tests/support/robot_gallery) through every command that takes a
// URDF: fk against KDL, ik, bench ik, a short run in arm mode, render; and its bad input.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "render/png_image.h"
#include "support/cli_runner.h"
#include "support/golden_image.h"
#include "support/kdl_oracle.h"
#include "support/robot_gallery.h"
#include "support/test_paths.h"

namespace {

namespace fs = std::filesystem;
using isoemp::test::run_isoemp;

const isoemp::test::Gallery& gallery() {
  static const isoemp::test::Gallery g = [] {
    const std::string ws = isoemp::test::temp_path("cli_gallery_ws");
    fs::remove_all(ws);
    auto g = isoemp::test::write_gallery(ws);
    // Resolved as a ROS 1 workspace would: the folder is not named as the package.
    setenv("ROS_PACKAGE_PATH", (ws + "/src").c_str(), 1);
    return g;
  }();
  return g;
}

Eigen::Isometry3d pose_of(const std::string& fk_json) {
  const auto j = nlohmann::json::parse(fk_json);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    t.translation()[r] = j["position"][r];
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = j["rotation"][r][c];
  }
  return t;
}

TEST(RobotGalleryCli, FkMatchesKdlOnBothBranches) {
  std::string err, out;
  ASSERT_EQ(
      run_isoemp("fk " + gallery().urdf + " --tip gallery_tcp --q 0.3,-0.4,0.8,1.1", &err, &out), 0)
      << err;
  const isoemp::test::KdlOracle tcp(gallery().urdf, "base_link", "gallery_tcp");
  EXPECT_LT((pose_of(out).matrix() - tcp.tip_pose(Eigen::Vector4d(0.3, -0.4, 0.8, 1.1)).matrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-9);
  // The right finger's chain: five values, the last one the left finger's (it mimics it).
  ASSERT_EQ(run_isoemp("fk " + gallery().urdf +
                           " --base base_link --tip right_finger --q 0.3,-0.4,0.8,1.1,0.03",
                       &err, &out),
            0)
      << err;
  const isoemp::test::KdlOracle right(gallery().urdf, "base_link", "right_finger");
  Eigen::VectorXd q(5);
  q << 0.3, -0.4, 0.8, 1.1, 0.5 * 0.03 + 0.002;
  EXPECT_LT((pose_of(out).matrix() - right.tip_pose(q).matrix()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(RobotGalleryCli, WithoutATipEveryCommandListsTheLeaves) {
  for (const std::string& command :
       {"fk " + gallery().urdf + " --q 0,0,0,0,0", "ik " + gallery().urdf + " --position 0.3,0,0.5",
        "bench ik " + gallery().urdf + " --count 10"}) {
    std::string err;
    EXPECT_EQ(run_isoemp(command, &err), 2) << command;
    EXPECT_NE(err.find("left_finger (5), right_finger (5), gallery_tcp (4)"), std::string::npos)
        << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
}

TEST(RobotGalleryCli, IkAndBenchIkOnTheChosenChain) {
  std::string err, out;
  ASSERT_EQ(
      run_isoemp("ik " + gallery().urdf + " --tip gallery_tcp --position 0.35,0.2,0.6", &err, &out),
      0)
      << err;
  const auto ik = nlohmann::json::parse(out);
  EXPECT_TRUE(ik["converged"].get<bool>()) << out;
  ASSERT_EQ(ik["q"].size(), 4u);
  const isoemp::test::KdlOracle tcp(gallery().urdf, "base_link", "gallery_tcp");
  const std::vector<double> q = ik["q"];
  EXPECT_LT((tcp.tip_pose(Eigen::Map<const Eigen::VectorXd>(q.data(), 4)).translation() -
             Eigen::Vector3d(0.35, 0.2, 0.6))
                .norm(),
            1e-4);
  ASSERT_EQ(run_isoemp("bench ik " + gallery().urdf +
                           " --base base_link --tip left_finger --mode position --count 20",
                       &err, &out),
            0)
      << err;
  EXPECT_NE(out.find("base_link -> left_finger (5 DoF)"), std::string::npos) << out;
  EXPECT_NE(out.find("ratio warm="), std::string::npos) << out;
}

// A short arm-mode search with Collada collision meshes, and the same with STL: the same
// clearances along the result, the same costs.
std::string write_scene(const std::string& name, const std::string& urdf, const std::string& tip) {
  nlohmann::json s = {
      {"name", name},
      {"robot", {{"urdf", urdf}, {"base_link", "base_link"}, {"tip_link", tip}}},
      {"demonstration",
       {{"file", isoemp::test::asset("demos/golf_swing.csv")}, {"scale", {0.4, 0.4, 0.4}}}},
      {"location", {{"xyz", {0.45, 0.0, 0.55}}, {"rpy", {0, 0, 0}}}},
      {"shape", {{"basis", 8}, {"sigma", 0.02}}},
      {"ik",
       {{"mode", "position"},
        {"max_iterations", 30},
        {"q0", tip == "gallery_tcp" ? std::vector<double>{0, 0.5, 0.9, 0}
                                    : std::vector<double>{0, 0.5, 0.9, 0, 0.02}}}},
      {"collision", {{"mode", "arm"}, {"margin", 0.03}, {"link_shapes", "urdf"}}},
      {"obstacles",
       {{{"type", "sphere"}, {"center", {0.3, -0.35, 0.5}}, {"radius", 0.12}},
        {{"type", "box"}, {"center", {-0.1, 0.45, 0.4}}, {"size", {0.2, 0.2, 0.8}}}}},
      {"optimizer", {{"method", "reps"}, {"rollouts", 4}, {"updates", 2}, {"seed", 3}}}};
  return isoemp::test::write_temp_file(name + ".json", s.dump(2));
}

std::vector<double> clearance_column(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    for (int k = 0; k <= 12 && std::getline(row, cell, ','); ++k) {
      if (k == 12) out.push_back(std::stod(cell));
    }
  }
  return out;
}

TEST(RobotGalleryCli, ShortArmRunWithColladaCollisionEqualsStl) {
  std::vector<std::vector<double>> clearances;
  std::vector<double> collision_costs;
  for (const std::string& urdf : {gallery().urdf, gallery().urdf_collada_collision}) {
    const std::string out =
        isoemp::test::temp_path("gallery_run_" + std::to_string(clearances.size()));
    fs::remove_all(out);
    std::string err;
    ASSERT_EQ(run_isoemp("run " + write_scene("gallery_run", urdf, "gallery_tcp") +
                             " --threads 1 --quiet --out " + out,
                         &err),
              0)
        << err;
    const std::string csv = isoemp::test::read_text_file(out + "/trajectory.csv");
    ASSERT_NE(csv.find(",clearance,"), std::string::npos);
    clearances.push_back(clearance_column(csv));
    const auto summary = nlohmann::json::parse(isoemp::test::read_text_file(out + "/summary.json"));
    collision_costs.push_back(summary["final"]["collision"].get<double>());
  }
  ASSERT_EQ(clearances[0].size(), clearances[1].size());
  ASSERT_GT(clearances[0].size(), 10u);
  for (size_t t = 0; t < clearances[0].size(); ++t) {
    EXPECT_NEAR(clearances[0][t], clearances[1][t], 1e-9) << t;
  }
  EXPECT_NEAR(collision_costs[0], collision_costs[1], 1e-9);
}

TEST(RobotGalleryCli, RenderDrawsTheSceneChainWithColladaVisuals) {
  const std::string png = isoemp::test::temp_path("gallery_render.png");
  std::string err;
  ASSERT_EQ(run_isoemp("render " + write_scene("gallery_render", gallery().urdf, "right_finger") +
                           " --png " + png + " --size 480x360 --camera -60,20,2.6,0.2,0,0.6",
                       &err),
            0)
      << err;
  isoemp::test::expect_matches_golden(isoemp::read_png(png), "gallery_render");
}

TEST(RobotGalleryCli, BadInputIsOneLineAndStatus2) {
  const fs::path dir = fs::path(gallery().package_dir) / "urdf";
  std::ifstream in(gallery().urdf);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto variant = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    std::ofstream((dir / name).string()) << t;
    return (dir / name).string();
  };
  struct Bad {
    std::string args, expect;
  };
  const std::string missing =
      variant("missing_mesh.urdf", "meshes/visual/link3.dae", "meshes/visual/link3_gone.dae");
  const std::string mimic =
      variant("bad_mimic.urdf", "<mimic joint=\"finger_joint1\"", "<mimic joint=\"finger_joint9\"");
  // An unreadable Collada file: found, but not Collada inside.
  const std::string broken_dae = gallery().package_dir + "/meshes/visual/broken.dae";
  std::ofstream(broken_dae) << "<COLLADA version=\"1.4.1\"><library_geometries>";
  const std::string broken =
      variant("broken_mesh.urdf", "meshes/visual/link2.dae", "meshes/visual/broken.dae");
  const std::string png = isoemp::test::temp_path("never.png");
  for (const Bad& bad :
       {Bad{"fk " + missing + " --tip gallery_tcp --q 0,0,0,0",
            "mesh 'package://gallery_description/meshes/visual/link3_gone.dae' not found; "
            "searched"},
        Bad{"fk " + mimic + " --tip gallery_tcp --q 0,0,0,0",
            "joint 'finger_joint2' mimics joint 'finger_joint9', which the URDF does not have"},
        Bad{"render " + write_scene("gallery_broken", broken, "gallery_tcp") + " --png " + png,
            broken_dae + ": cannot read mesh"}}) {
    std::string err;
    EXPECT_EQ(run_isoemp(bad.args, &err), 2) << bad.args;
    EXPECT_NE(err.find(bad.expect), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
