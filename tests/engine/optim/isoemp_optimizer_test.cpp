#include "optim/isoemp_optimizer.h"

#include <gtest/gtest.h>

#include "scene/problem_builder.h"
#include "scene/scene.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

class Recorder : public OptimizationObserver {
 public:
  void on_snapshot(const std::shared_ptr<const Snapshot>& s) override { seen.push_back(s); }
  std::vector<std::shared_ptr<const Snapshot>> seen;
};

TEST(IsoempOptimizer, LetterSceneHalvesItsCostAndClearsTheForbiddenArea) {
  const Scene scene = load_scene(test::asset("scenes/letter_a_planar3r.json"));
  const auto problem = build_problem(scene);
  IsoempOptimizer optimizer(problem);
  Recorder recorder;
  optimizer.add_observer(&recorder);
  const auto last = optimizer.run();
  ASSERT_EQ(static_cast<int>(recorder.seen.size()), scene.optimizer.updates + 1);
  const Snapshot& first = *recorder.seen.front();
  EXPECT_GT(first.cost.collision, 0.0);  // the original letter crosses the forbidden area
  EXPECT_LT(last->cost.total, 0.5 * first.cost.total);
  const Obstacle& forbidden = scene.obstacles.at(0);
  for (int t = 0; t < last->X_W.rows(); ++t) {
    const double d =
        (last->X_W.row(t).transpose() - forbidden.pose.translation()).norm() - forbidden.radius;
    EXPECT_GT(d, 0.0) << "step " << t;
  }
  for (size_t k = 1; k < recorder.seen.size(); ++k)
    EXPECT_EQ(recorder.seen[k]->update, static_cast<int>(k));
}

TEST(IsoempOptimizer, FrozenShapeMovesOnlyTheLocation) {
  Scene scene = load_scene(test::asset("scenes/golf_lwr4.json"));
  scene.shape.sigma = 0.0;
  scene.optimizer.updates = 5;
  scene.optimizer.rollouts = 8;
  const auto problem = build_problem(scene);
  IsoempOptimizer optimizer(problem);
  const auto last = optimizer.run();
  EXPECT_EQ(last->theta.theta_S, problem->theta0.theta_S);
  EXPECT_GT((last->theta.theta_L - problem->theta0.theta_L).norm(), 1e-4);
  EXPECT_LT((last->X_D - problem->basis.reconstruct(problem->theta0.theta_S)).norm(), 1e-12);
}

TEST(IsoempOptimizer, LockedComponentsStayPut) {
  Scene scene = load_scene(test::asset("scenes/golf_lwr4.json"));
  scene.location.locked[5] = true;  // yaw, as in the paper's real-robot experiment
  scene.optimizer.updates = 4;
  scene.optimizer.rollouts = 6;
  const auto problem = build_problem(scene);
  const auto last = IsoempOptimizer(problem).run();
  EXPECT_EQ(last->theta.theta_L[5], problem->theta0.theta_L[5]);
}

TEST(IsoempOptimizer, ResultIsBitIdenticalForAnyThreadCount) {
  Scene scene = load_scene(test::asset("scenes/golf_irb140.json"));
  scene.optimizer.updates = 4;
  scene.optimizer.rollouts = 7;
  const auto problem = build_problem(scene);
  const auto one = IsoempOptimizer(problem, 1).run();
  const auto two = IsoempOptimizer(problem, 2).run();
  const auto three = IsoempOptimizer(problem, 3).run();
  EXPECT_EQ(one->q, two->q);
  EXPECT_EQ(one->q, three->q);
  EXPECT_EQ(one->theta.theta_S, two->theta.theta_S);
  EXPECT_EQ(one->cost.total, three->cost.total);
}

TEST(IsoempOptimizer, SuccessStopsEarly) {
  Scene scene = load_scene(test::asset("scenes/golf_irb140.json"));
  scene.optimizer.updates = 50;
  scene.optimizer.rollouts = 4;
  scene.optimizer.min_total_cost = 1e9;  // the first clean roll-out already succeeds
  const auto problem = build_problem(scene);
  IsoempOptimizer optimizer(problem);
  const auto last = optimizer.run();
  EXPECT_TRUE(last->converged);
  EXPECT_EQ(last->update, 0);
  EXPECT_FALSE(optimizer.step());
}

TEST(IsoempOptimizer, PiSquaredAlsoImprovesTheLetter) {
  Scene scene = load_scene(test::asset("scenes/letter_a_planar3r.json"));
  scene.optimizer.method = UpdaterMethod::kPi2;
  scene.optimizer.updates = 30;
  const auto problem = build_problem(scene);
  IsoempOptimizer optimizer(problem);
  const auto last = optimizer.run();
  EXPECT_LT(last->cost.total, 0.5 * optimizer.history().front()->cost.total);
}

}  // namespace
}  // namespace isoemp
