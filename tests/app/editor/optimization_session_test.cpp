#include "optimization_session.h"

#include <gtest/gtest.h>

#include "optim/isoemp_optimizer.h"
#include "scene/problem_builder.h"
#include "support/test_paths.h"

namespace isoemp::editor {
namespace {

Scene letter() {
  Scene s = load_scene(test::asset("scenes/letter_a_planar3r.json"));
  s.optimizer.rollouts = 8;
  s.optimizer.updates = 20;
  return s;
}

TEST(OptimizationSession, StepsMatchTheBatchSearch) {
  OptimizationSession session(2);
  const Scene scene = letter();
  session.set_scene(scene, 1);
  session.wait_idle();
  auto view = session.view();
  ASSERT_TRUE(view->error.empty()) << view->error;
  ASSERT_NE(view->latest(), nullptr);
  EXPECT_EQ(view->latest()->update, 0);
  EXPECT_EQ(view->scene_revision, 1);

  session.step(3);
  session.wait_idle();
  view = session.view();
  ASSERT_EQ(view->latest()->update, 3);  // the view shows the third update's result

  IsoempOptimizer batch(build_problem(scene), 1);
  for (int k = 0; k < 3; ++k) batch.step();
  batch.evaluate();
  EXPECT_EQ(view->latest()->cost.total, batch.history().back()->cost.total);
}

TEST(OptimizationSession, AWeightChangeTakesEffectWithoutARestart) {
  OptimizationSession session(1);
  Scene scene = letter();
  session.set_scene(scene, 1);
  session.step(2);
  session.wait_idle();
  const double before = session.view()->latest()->cost.dissimilarity;
  ASSERT_GT(before, 0.0);
  scene.weights.v1 *= 2.0;
  session.set_scene(scene, 2);
  session.wait_idle();
  const auto view = session.view();
  EXPECT_EQ(view->latest()->update, 2);  // same search, re-priced
  EXPECT_NEAR(view->latest()->cost.dissimilarity, 2.0 * before, 1e-9 * before);
  EXPECT_EQ(view->scene_revision, 2);
}

TEST(OptimizationSession, ABasisChangeRestartsTheSearch) {
  OptimizationSession session(1);
  Scene scene = letter();
  session.set_scene(scene, 1);
  session.step(2);
  session.wait_idle();
  scene.shape.basis = 12;
  session.set_scene(scene, 2);
  session.wait_idle();
  EXPECT_EQ(session.view()->latest()->update, 0);
  EXPECT_NE(session.view()->message.find("restarted"), std::string::npos);
}

TEST(OptimizationSession, RunsUntilDoneAndResets) {
  OptimizationSession session(2);
  Scene scene = letter();
  scene.optimizer.updates = 4;
  session.set_scene(scene, 1);
  session.run();
  session.wait_idle();
  auto view = session.view();
  EXPECT_TRUE(view->done);
  EXPECT_FALSE(view->running);
  EXPECT_EQ(view->latest()->update, 4);
  EXPECT_LT(view->latest()->cost.total, view->history.front()->cost.total);
  session.reset();
  session.wait_idle();
  EXPECT_EQ(session.view()->latest()->update, 0);
  EXPECT_EQ(session.view()->history.size(), 1u);
}

TEST(OptimizationSession, ABadSceneIsAnErrorNotACrash) {
  OptimizationSession session(1);
  Scene scene = letter();
  scene.robot.urdf = "no_such_robot.urdf";
  session.set_scene(scene, 1);
  session.run();
  session.wait_idle();
  const auto view = session.view();
  EXPECT_NE(view->error.find("no_such_robot.urdf"), std::string::npos) << view->error;
  EXPECT_EQ(view->problem, nullptr);
  EXPECT_FALSE(view->running);
  session.set_scene(letter(), 2);  // fixed: the search is back
  session.wait_idle();
  EXPECT_TRUE(session.view()->error.empty());
  EXPECT_NE(session.view()->latest(), nullptr);
}

}  // namespace
}  // namespace isoemp::editor
