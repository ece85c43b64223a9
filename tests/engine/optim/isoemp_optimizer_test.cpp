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

// The paper's Algorithm 2 verbatim (REPS over the fixed covariance, the last clean roll-out
// delivered) from three placements of the letter that letter-a's 25 resemble. 6fb2cb8 made each
// step after one that gave up inherit a damping of about 1e9 (LevenbergMarquardtIk): the arm
// froze for several steps at a time and these ended at 230, 245 and 181 (now about 46, 31, 43).
TEST(IsoempOptimizer, PaperSearchReachesTheLetterFromOtherPlacements) {
  const double dx[] = {-0.04, 0.02, -0.02}, dy[] = {0.03, 0.04, -0.045},
               yaw[] = {-0.15, 0.05, 0.18};
  for (int k = 0; k < 3; ++k) {
    Scene scene = load_scene(test::asset("scenes/letter_a_planar3r.json"));
    scene.location.xyz.x() += dx[k];
    scene.location.xyz.y() += dy[k];
    scene.location.rpy.z() += yaw[k];
    OptimizerSettings& o = scene.optimizer;
    o.method = UpdaterMethod::kReps;
    o.covariance = CovarianceUpdate::kFixed;
    o.decay = 1.0;
    o.deliver = Delivery::kLast;
    o.tolerance = 0.0;
    o.updates = 60;
    o.rollouts = 20;
    o.seed = 1002 + k;
    IsoempOptimizer optimizer(build_problem(scene));
    EXPECT_LT(optimizer.run()->cost.total, 100.0) << "placement " << k;
  }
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

// A first guess that cannot be bettered: the swing where the IRB 140 follows it exactly, no
// obstacles or via-points, so every sample costs more than the clean roll-out of theta_0.
TEST(IsoempOptimizer, DeliversTheBestEvenWhenTheFirstGuessIsOptimal) {
  Scene scene = load_scene(test::asset("scenes/golf_irb140.json"));
  scene.obstacles.clear();
  scene.via_points.clear();
  scene.optimizer.updates = 8;
  scene.optimizer.rollouts = 6;
  scene.optimizer.decay = 1.0;
  const auto problem = build_problem(scene);
  IsoempOptimizer best(problem);
  best.run();
  const Snapshot& initial = *best.history().front();
  double lowest = initial.cost.total;
  for (const auto& s : best.history()) lowest = std::min(lowest, s->cost.total);
  EXPECT_EQ(best.result()->cost.total, lowest);
  EXPECT_LE(best.result()->cost.total, initial.cost.total);
  EXPECT_EQ(best.result(), best.best());

  auto verbatim = std::make_shared<Problem>(*problem);
  verbatim->optimizer.deliver = Delivery::kLast;
  IsoempOptimizer last(verbatim);
  last.run();
  EXPECT_EQ(last.result(), last.history().back());
  EXPECT_EQ(last.history().back()->cost.total, best.history().back()->cost.total);
}

TEST(IsoempOptimizer, EveryMethodIsBitIdenticalForAnyThreadCount) {
  Scene scene = load_scene(test::asset("scenes/golf_irb140.json"));
  scene.optimizer.updates = 4;
  scene.optimizer.rollouts = 7;
  for (const auto& [method, covariance] :
       {std::pair{UpdaterMethod::kReps, CovarianceUpdate::kAdapted},
        std::pair{UpdaterMethod::kPi2, CovarianceUpdate::kFixed},
        std::pair{UpdaterMethod::kCmaes, CovarianceUpdate::kFixed}}) {
    scene.optimizer.method = method;
    scene.optimizer.covariance = covariance;
    const auto problem = build_problem(scene);
    IsoempOptimizer one(problem, 1), two(problem, 2), three(problem, 3);
    one.run();
    two.run();
    three.run();
    EXPECT_EQ(one.history().back()->q, two.history().back()->q);
    EXPECT_EQ(one.history().back()->q, three.history().back()->q);
    EXPECT_EQ(one.theta().theta_S, three.theta().theta_S);
    EXPECT_EQ(one.exploration_scale(), two.exploration_scale());
  }
}

// The issue that made the search deliver its best: with the shipped settings (REPS over an
// adapted covariance, delivering the best), the letter ends lower after 60 updates than the
// paper's fixed exploration ever got, seed for seed.
TEST(IsoempOptimizer, DefaultsBeatTheFixedExplorationsBestOnTheLetter) {
  const Scene scene = load_scene(test::asset("scenes/letter_a_planar3r.json"));
  ASSERT_EQ(scene.optimizer.updates, 60);
#ifdef ISOEMP_TEST_UNDER_SANITIZER
  const std::uint64_t seeds = 3;  // the same code; each of the three wins in every build
  const int needed = 3;
#else
  const std::uint64_t seeds = 10;
  const int needed = 9;
#endif
  int wins = 0;
  std::string costs;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    Scene ours = scene;
    ours.optimizer.seed = seed;
    Scene paper = ours;
    paper.optimizer.method = UpdaterMethod::kReps;
    paper.optimizer.covariance = CovarianceUpdate::kFixed;
    paper.optimizer.decay = 1.0;
    IsoempOptimizer a(build_problem(ours)), b(build_problem(paper));
    a.run();
    b.run();
    const double delivered = a.result()->cost.total, best_seen = b.best()->cost.total;
    wins += delivered < best_seen ? 1 : 0;
    costs += " " + std::to_string(delivered) + "/" + std::to_string(best_seen);
  }
  EXPECT_GE(wins, needed) << "delivered/best seen:" << costs;
}

TEST(IsoempOptimizer, ToleranceEndsTheSearchOnceTheBestStopsImproving) {
  Scene scene = load_scene(test::asset("scenes/letter_a_planar3r.json"));
  scene.optimizer.updates = 400;
  scene.optimizer.tolerance = 1e-3;
  scene.optimizer.patience = 10;
  IsoempOptimizer optimizer(build_problem(scene));
  const auto last = optimizer.run();
  EXPECT_TRUE(last->converged);
  EXPECT_FALSE(last->success);
  EXPECT_LT(last->update, 400);
  const auto& h = optimizer.history();
  ASSERT_GT(h.size(), 11u);
  double before = h.front()->cost.total, now = before;
  for (size_t k = 0; k < h.size(); ++k) {
    if (k + 10 < h.size()) before = std::min(before, h[k]->cost.total);
    now = std::min(now, h[k]->cost.total);
  }
  EXPECT_LE(before - now, 1e-3 * before);

  // Resuming goes on from the current theta, with a fresh window.
  const PolicyParameters theta = optimizer.theta();
  optimizer.resume(3);
  ASSERT_FALSE(optimizer.done());
  ASSERT_TRUE(optimizer.step());
  EXPECT_EQ(optimizer.update(), last->update + 1);
  EXPECT_NE(optimizer.theta().theta_S, theta.theta_S);
}

// The history keeps every update's parameters and costs, but paths only where they are read:
// the first, the best and the latest.
TEST(IsoempOptimizer, HistoryKeepsPathsOnlyForTheFirstTheBestAndTheLatest) {
  Scene scene = load_scene(test::asset("scenes/letter_a_planar3r.json"));
  scene.optimizer.updates = 40;
  const auto problem = build_problem(scene);
  const Eigen::Index T = problem->X_H.rows();
  const auto check = [&](const IsoempOptimizer& optimizer, const char* when) {
    const auto& h = optimizer.history();
    int with_paths = 0;
    for (size_t k = 0; k < h.size(); ++k) {
      const Snapshot& s = *h[k];
      const bool paths = s.q.rows() == T;
      with_paths += paths ? 1 : 0;
      EXPECT_TRUE(paths ||
                  (s.q.size() == 0 && s.X_D.size() == 0 && s.X_W.size() == 0 && s.e.size() == 0))
          << when << " update " << s.update;
      EXPECT_EQ(s.theta.theta_S.rows(), problem->theta0.theta_S.rows());
      EXPECT_GT(s.cost.total, 0.0);
      if (k == 0 || k + 1 == h.size() || h[k] == optimizer.best()) {
        EXPECT_TRUE(paths) << when << " update " << s.update;
      }
    }
    EXPECT_LE(with_paths, 3) << when;
    EXPECT_EQ(optimizer.result()->q.rows(), T) << when;
    EXPECT_EQ(optimizer.result()->X_W.rows(), T) << when;
  };
  IsoempOptimizer ran(problem, 2);
  Recorder seen;
  ran.add_observer(&seen);
  ran.run();
  ASSERT_EQ(ran.history().size(), 41u);
  check(ran, "after run()");
  // Observers got every snapshot whole, and the history kept the same costs.
  for (size_t k = 0; k < seen.seen.size(); ++k) {
    EXPECT_EQ(seen.seen[k]->q.rows(), T);
    EXPECT_EQ(seen.seen[k]->cost.total, ran.history()[k]->cost.total);
  }
  EXPECT_LT(ran.best()->cost.total, ran.history().front()->cost.total);

  // The editor's way: a step, then its result at once; re-priced twice over; a swapped-in
  // problem, re-priced.
  IsoempOptimizer stepped(problem, 1);
  stepped.evaluate();
  for (int i = 0; i < 12; ++i) {
    if (stepped.step()) stepped.evaluate();
    check(stepped, "stepping");
  }
  stepped.evaluate();
  stepped.evaluate();
  check(stepped, "re-priced");
  stepped.set_problem(problem);
  stepped.evaluate();
  check(stepped, "after set_problem");
}

// run() may hold a clean roll-out back to run beside the next update's noisy ones (with 6
// noisy roll-outs on 2 or 3 threads it does); the search must be the one step() makes, also
// when a held-back roll-out is the one that ends it and the search goes back to its update.
TEST(IsoempOptimizer, RunMakesTheSearchStepMakes) {
  Scene scene = load_scene(test::asset("scenes/letter_a_planar3r.json"));
  scene.optimizer.updates = 400;
  scene.optimizer.rollouts = 6;
  scene.optimizer.tolerance = 1e-3;
  scene.optimizer.patience = 10;
  for (const int threads : {2, 3}) {
    for (const int budget : {400, 7}) {  // ended by convergence, then by the budget
      scene.optimizer.updates = budget;
      const auto problem = build_problem(scene);
      IsoempOptimizer ran(problem, threads), stepped(problem, threads);
      Recorder seen;
      ran.add_observer(&seen);
      ran.run();
      while (stepped.step()) {
      }
      const auto& a = ran.history();
      const auto& b = stepped.history();
      ASSERT_EQ(a.size(), b.size()) << threads << " threads, " << budget << " updates";
      ASSERT_EQ(seen.seen.size(), a.size());
      for (size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k]->update, b[k]->update);
        EXPECT_EQ(seen.seen[k]->update, b[k]->update);  // in update order
        EXPECT_EQ(a[k]->cost.total, b[k]->cost.total);
        EXPECT_EQ(a[k]->converged, b[k]->converged);
      }
      EXPECT_EQ(ran.result()->q, stepped.result()->q);
      EXPECT_EQ(ran.update(), stepped.update());
      EXPECT_EQ(ran.theta().theta_S, stepped.theta().theta_S);
      EXPECT_EQ(ran.theta().theta_L, stepped.theta().theta_L);
      EXPECT_EQ(ran.exploration_scale(), stepped.exploration_scale());
      if (budget == 400) {
        EXPECT_TRUE(a.back()->converged);
        EXPECT_LT(ran.update(), 400);
        // Resumed, both go on alike.
        ran.resume(4);
        stepped.resume(4);
        ran.run();
        while (stepped.step()) {
        }
        EXPECT_EQ(ran.history().size(), stepped.history().size());
        EXPECT_EQ(ran.theta().theta_S, stepped.theta().theta_S);
        EXPECT_EQ(ran.history().back()->cost.total, stepped.history().back()->cost.total);
      }
    }
  }
}

}  // namespace
}  // namespace isoemp
