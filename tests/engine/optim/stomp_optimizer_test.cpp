#include "optim/stomp_optimizer.h"

#include <gtest/gtest.h>

#include "optim/isoemp_optimizer.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

std::shared_ptr<Problem> letter(int updates, int rollouts) {
  Scene scene = load_scene(test::asset("scenes/letter_a_planar3r.json"));
  scene.optimizer.updates = updates;
  scene.optimizer.rollouts = rollouts;
  return build_problem(scene);
}

TEST(StompOptimizer, StartsFromIsoempsFirstCleanRolloutAndLowersTheCost) {
  const auto problem = letter(15, 10);
  IsoempOptimizer isoemp(problem, 1);
  isoemp.step();
  StompOptimizer stomp(problem);
  const auto last = stomp.run();
  const Snapshot& first = *stomp.history().front();
  EXPECT_TRUE(first.q.isApprox(isoemp.history().front()->q, 1e-12));
  EXPECT_EQ(first.cost.ik, 0.0);             // no IK: the FK path is the trajectory
  EXPECT_GT(first.cost.dissimilarity, 0.0);  // the letter is partly out of reach
  EXPECT_LT(last->cost.total, first.cost.total);
  EXPECT_EQ(static_cast<int>(stomp.history().size()), 16);
}

TEST(StompOptimizer, JointsStayInTheLimitsAndEndsFloat) {
  const auto problem = letter(5, 8);
  StompSettings settings;
  settings.sigma = 0.5;  // large enough to hit the limits often
  StompOptimizer stomp(problem, settings);
  const auto last = stomp.run();
  const Eigen::VectorXd lo = problem->model->lower_limits(), hi = problem->model->upper_limits();
  for (int t = 0; t < last->q.rows(); ++t) {
    for (int j = 0; j < last->q.cols(); ++j) {
      EXPECT_GE(last->q(t, j), lo[j] - 1e-12);
      EXPECT_LE(last->q(t, j), hi[j] + 1e-12);
    }
  }
  const Snapshot& first = *stomp.history().front();
  EXPECT_GT((last->q.row(0) - first.q.row(0)).norm(), 1e-4);  // clipped noise: the start moves
}

TEST(StompOptimizer, SameResultForOneAndTwoThreads) {
  const auto problem = letter(4, 6);
  StompOptimizer a(problem, {}, 1), b(problem, {}, 2);
  EXPECT_EQ(a.run()->q, b.run()->q);
}

}  // namespace
}  // namespace isoemp
