// The run panel's Simulate: the Bullet replay as a snapshot to play and the executed path.
#include "dynamics_playback.h"

#include <gtest/gtest.h>

#include "optim/isoemp_optimizer.h"
#include "report/delivered_trajectory.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"
#include "support/test_paths.h"

namespace isoemp::editor {
namespace {

TEST(DynamicsPlayback, ReplaysTheDeliveredTimingOnceAndKeepsItsShape) {
  Scene scene = load_scene(test::asset("scenes/golf_irb140.json"));
  scene.optimizer.updates = 1;
  scene.optimizer.rollouts = 4;
  const auto problem = build_problem(scene);
  IsoempOptimizer optimizer(problem, 1);
  const auto latest = optimizer.run();
  const DeliveredTrajectory delivered = deliver(*problem, *latest);
  DynamicsPlayback playback;
  update_dynamics_playback(*problem, latest, delivered.timing, playback);
  ASSERT_TRUE(playback.simulated) << playback.summary;
  EXPECT_EQ(playback.source, latest.get());
  EXPECT_EQ(playback.simulated->q.rows(), latest->q.rows());
  EXPECT_EQ(playback.simulated->q.cols(), latest->q.cols());
  EXPECT_FALSE(playback.executed.empty());
  EXPECT_NE(playback.summary.find("dynamics: mean/max end-effector tracking error"),
            std::string::npos);
  // The simulated robot starts where the kinematic one does.
  EXPECT_LT((playback.simulated->q.row(0) - latest->q.row(0)).norm(), 1e-9);
  const auto* kept = playback.simulated.get();
  // The same snapshot: not recomputed.
  update_dynamics_playback(*problem, latest, delivered.timing, playback);
  EXPECT_EQ(playback.simulated.get(), kept);
}

}  // namespace
}  // namespace isoemp::editor
