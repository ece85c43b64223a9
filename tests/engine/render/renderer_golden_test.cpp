// Screenshot regression tests: the offscreen renderer against tests/golden/, no display.
#include "render/renderer.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "optim/isoemp_optimizer.h"
#include "optim/rollout.h"
#include "render/gl_context.h"
#include "render/headless_picture.h"
#include "scene/problem_builder.h"
#include "support/golden_image.h"
#include "support/offscreen_render_suite.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

constexpr int kWidth = 480;
constexpr int kHeight = 360;

class RendererGolden : public test::OffscreenRenderSuite<kWidth, kHeight> {};

Snapshot initial_snapshot(const Problem& problem) {
  RolloutWorkspace workspace(problem);
  Rollout clean;
  run_rollout(problem, problem.theta0, derive_seed(problem.optimizer.seed, 0, ~0ull), workspace,
              clean);
  return to_snapshot(std::move(clean));
}

OrbitCamera camera(double azimuth_deg, double elevation_deg, double distance,
                   const Eigen::Vector3d& target) {
  OrbitCamera c;
  c.azimuth = azimuth_deg * M_PI / 180;
  c.elevation = elevation_deg * M_PI / 180;
  c.distance = distance;
  c.target = target;
  return c;
}

TEST_F(RendererGolden, EachShippedRobotAtItsZeroPose) {
  for (const char* robot : {"lwr4", "irb140", "scara", "planar3r"}) {
    RenderFrame frame;
    frame.robot = std::make_shared<RobotModel>(
        RobotModel::from_urdf_file(test::asset(std::string("robots/") + robot + ".urdf")));
    frame.poses.push_back({Eigen::VectorXd::Zero(frame.robot->dof()), 1.0f, {}});
    frame.axes.push_back({Eigen::Isometry3d::Identity(), 0.2});
    const Eigen::AlignedBox3d box = frame.bounds();
    test::expect_matches_golden(
        render(frame, camera(35, 20, 1.5 * box.diagonal().norm(), box.center())),
        std::string("robot_") + robot);
  }
}

TEST_F(RendererGolden, LetterSceneBeforeAndAfterOptimization) {
  const auto problem = build_problem(load_scene(test::asset("scenes/letter_a_planar3r.json")));
  const OrbitCamera top = camera(-90, 89, 2.4, {0.65, 0.2, 0});
  test::expect_matches_golden(
      render(make_render_frame(*problem, initial_snapshot(*problem), {}), top), "letter_before");
  IsoempOptimizer optimizer(problem, 1);
  const auto last = optimizer.run();
  test::expect_matches_golden(render(make_render_frame(*problem, *last, {}), top), "letter_after");
}

TEST_F(RendererGolden, GolfSceneWithObstaclesAndAViaPoint) {
  Scene scene = load_scene(test::asset("scenes/golf_lwr4.json"));
  scene.via_points.front().speed = 3.0;  // shows the speed arrow too
  scene.demonstration.time_scale = 1.0;  // the picture at t = 2.2 s of the capture's own clock
  const auto problem = build_problem(scene);
  FrameOptions options;
  options.time = 2.2;
  options.ghosts = 3;
  test::expect_matches_golden(
      render(make_render_frame(*problem, initial_snapshot(*problem), options),
             camera(-60, 25, 3.2, {0.3, 0, 0.5})),
      "golf_lwr4_initial");
}

// The bounding box of the pixels that differ from the clear colour: {width, height}.
std::pair<int, int> drawn_extent(const Image& image) {
  int x0 = image.width, x1 = -1, y0 = image.height, y1 = -1;
  const int background[3] = {240, 240, 242};  // the renderer's clear colour
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const size_t i = (static_cast<size_t>(y) * image.width + x) * 4;
      bool drawn = false;
      for (int c = 0; c < 3; ++c) drawn |= std::abs(image.rgba[i + c] - background[c]) > 8;
      if (!drawn) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  return {std::max(0, x1 - x0 + 1), std::max(0, y1 - y0 + 1)};
}

TEST_F(RendererGolden, DefaultCameraFitsRobotAndPathsNotTheGrid) {
  // isoemp render's camera: the robot (at its pose) and the paths alone, grid, obstacles and
  // frames left out of the picture, span at least half of the picture's smaller side.
  for (const char* name :
       {"letter_a_planar3r", "golf_lwr4", "golf_lwr4_arm", "golf_irb140", "golf_scara"}) {
    const auto problem =
        build_problem(load_scene(test::asset(std::string("scenes/") + name + ".json")));
    const Snapshot snapshot = initial_snapshot(*problem);
    PictureOptions options;
    options.width = kWidth;
    options.height = kHeight;
    const OrbitCamera camera = picture_camera(*problem, snapshot, options);
    RenderFrame frame = make_render_frame(*problem, snapshot, options.frame);
    frame.grid = false;
    frame.obstacles.clear();
    frame.axes.clear();
    const auto [w, h] = drawn_extent(render(frame, camera));
    EXPECT_GE(std::max(w, h), kHeight / 2) << name << ": " << w << " x " << h;
    EXPECT_LT(std::max(w, h), kWidth) << name << ": nothing may be cut off";
    std::printf("%s: robot and paths span %d x %d of %d x %d\n", name, w, h, kWidth, kHeight);
  }
}

TEST_F(RendererGolden, PixelsAreOpaqueAndRowsTopDown) {
  // A single red box high in the view: it must land in the top half of the image.
  RenderFrame frame;
  frame.grid = false;
  Obstacle box;
  box.type = Obstacle::Type::kBox;
  box.size = Eigen::Vector3d::Constant(0.2);
  box.pose.translation() = Eigen::Vector3d(0, 0, 0.5);
  frame.obstacles.push_back(box);
  const Image image = render(frame, camera(0, 0, 3.0, {0, 0, 0}));
  double top = 0, bottom = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const size_t i = (static_cast<size_t>(y) * kWidth + x) * 4;
      ASSERT_EQ(image.rgba[i + 3], 255);
      const bool reddish = image.rgba[i] > image.rgba[i + 2] + 20;
      (y < kHeight / 2 ? top : bottom) += reddish ? 1 : 0;
    }
  }
  EXPECT_GT(top, 100);
  EXPECT_EQ(bottom, 0);
}

}  // namespace
}  // namespace isoemp

namespace isoemp {
namespace {

TEST_F(RendererGolden, UrdfMeshVisualsLoadThroughPackageUris) {
  // <tmp>/my_robot/urdf/arm.urdf referring to package://my_robot/meshes/block.obj
  namespace fs = std::filesystem;
  const fs::path root = test::temp_path("ros_ws");
  fs::create_directories(root / "my_robot" / "urdf");
  fs::create_directories(root / "my_robot" / "meshes");
  std::ofstream(root / "my_robot" / "meshes" / "block.obj")
      << "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
         "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 "
         "7\nf 4 1 5\nf 4 5 8\n";
  std::ofstream(root / "my_robot" / "urdf" / "arm.urdf") << R"(<robot name="arm">
    <material name="green"><color rgba="0 0.8 0 1"/></material>
    <link name="base"/>
    <link name="block"><visual><geometry><mesh filename="package://my_robot/meshes/block.obj" scale="0.2 0.2 0.2"/></geometry>
      <material name="green"/></visual></link>
    <joint name="j" type="continuous"><parent link="base"/><child link="block"/><axis xyz="0 0 1"/></joint>
  </robot>)";
  setenv("ROS_PACKAGE_PATH", root.c_str(), 1);
  RenderFrame frame;
  frame.grid = false;
  frame.robot = std::make_shared<RobotModel>(
      RobotModel::from_urdf_file((root / "my_robot" / "urdf" / "arm.urdf").string()));
  ASSERT_EQ(frame.robot->links().back().visuals.size(), 1u);
  EXPECT_EQ(frame.robot->links().back().visuals[0].mesh,
            (root / "my_robot" / "meshes" / "block.obj").string());
  EXPECT_GT(frame.robot->links().back().visuals[0].rgba[1], 0.7);  // the named material's colour
  frame.poses.push_back({Eigen::VectorXd::Zero(1), 1.0f, {}});
  const Image image = render(frame, camera(30, 20, 1.5, Eigen::Vector3d::Zero()));
  int green = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4)
    green += image.rgba[i + 1] > image.rgba[i] + 40 ? 1 : 0;
  EXPECT_GT(green, 1000);
  unsetenv("ROS_PACKAGE_PATH");
}

}  // namespace
}  // namespace isoemp
