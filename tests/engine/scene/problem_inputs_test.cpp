// The editor's live edits rebuild the problem without reading the URDF and the demonstration
// again, unless what decides them (their fields, the files on disk) changed.
#include <chrono>
#include <filesystem>

#include <gtest/gtest.h>

#include "common/error.h"
#include "scene/problem_builder.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

namespace fs = std::filesystem;

TEST(ProblemInputs, EditsOfWeightsObstaclesViaPointsAndSettingsReadNoFile) {
  // A copy of the letter scene with its own demonstration file, to remove it later.
  const fs::path dir = test::temp_path("problem_inputs");
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(test::asset("demos/letter_a.csv"), dir / "letter_a.csv");
  Scene scene = load_scene(test::asset("scenes/letter_a_planar3r.json"));
  scene.demonstration.file = (dir / "letter_a.csv").string();

  ProblemInputs inputs;
  const auto first = build_problem(scene, inputs);
  EXPECT_EQ(inputs.robot_reads, 1);
  EXPECT_EQ(inputs.demonstration_reads, 1);

  scene.weights.v1 *= 2;
  Obstacle o;
  o.radius = 0.05;
  scene.obstacles.push_back(o);
  scene.via_points.push_back({});
  scene.via_points.back().time = 0.1;
  scene.optimizer.rollouts += 3;
  scene.location.xyz.x() += 0.1;
  scene.demonstration.scale *= 1.5;  // applied after reading
  const auto second = build_problem(scene, inputs);
  EXPECT_EQ(inputs.robot_reads, 1);
  EXPECT_EQ(inputs.demonstration_reads, 1);
  EXPECT_EQ(second->model, first->model);  // the same robot, shared
  EXPECT_NEAR(second->X_H(5, 0), 1.5 * first->X_H(5, 0), 1e-12);
  EXPECT_EQ(second->cost.via_points().size(), first->cost.via_points().size() + 1);

  // A change of how it is read reads it again; so does the file changed on disk.
  scene.demonstration.options.smooth = 3;
  build_problem(scene, inputs);
  EXPECT_EQ(inputs.demonstration_reads, 2);
  fs::last_write_time(dir / "letter_a.csv",
                      fs::last_write_time(dir / "letter_a.csv") + std::chrono::seconds(5));
  build_problem(scene, inputs);
  EXPECT_EQ(inputs.demonstration_reads, 3);
  fs::remove(dir / "letter_a.csv");
  EXPECT_THROW(build_problem(scene, inputs), Error);  // gone: said, not served from memory

  // The robot's fields read the URDF again.
  fs::copy_file(test::asset("demos/letter_a.csv"), dir / "letter_a.csv");
  EXPECT_EQ(inputs.robot_reads, 1);
  scene.robot.tool_xyz.x() += 0.01;
  build_problem(scene, inputs);
  EXPECT_EQ(inputs.robot_reads, 2);
}

}  // namespace
}  // namespace isoemp
