#include "optim/stomp_optimizer.h"

#include <gtest/gtest.h>

#include "kinematics/forward_kinematics.h"
#include "optim/isoemp_optimizer.h"
#include "policy/location_transform.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

Scene letter_scene(int updates, int rollouts) {
  Scene scene = load_scene(test::asset("scenes/letter_a_planar3r.json"));
  scene.optimizer.updates = updates;
  scene.optimizer.rollouts = rollouts;
  return scene;
}

std::shared_ptr<Problem> letter(int updates, int rollouts) {
  return build_problem(letter_scene(updates, rollouts));
}

TEST(StompOptimizer, StartsFromIsoempsFirstCleanRolloutAndLowersTheCost) {
  const auto problem = letter(15, 10);
  IsoempOptimizer isoemp(problem, 1);
  isoemp.step();
  StompOptimizer stomp(problem);
  const auto last = stomp.run();
  const Snapshot& first = *stomp.history().front();
  EXPECT_TRUE(first.q.isApprox(isoemp.history().front()->q, 1e-12));
  // The paper's cost: the FK path's distance to the demonstration in W costs its
  // dissimilarity v1 only, no IK term.
  EXPECT_GT(first.e.sum(), 0.0);  // the letter is partly out of reach
  EXPECT_EQ(first.cost.ik, 0.0);
  EXPECT_NEAR(first.cost.dissimilarity, problem->cost.weights().v1 * first.e.sum(), 1e-9);
  // With tracking weighted w, as ISOEMP weighs its IK residual, the analogue comes back.
  StompSettings tracked;
  tracked.tracking_weight = -1.0;
  const CostBreakdown c = StompOptimizer(problem, tracked).evaluate(first.q);
  EXPECT_NEAR(c.ik, problem->cost.weights().w * first.e.sum(), 1e-9);
  EXPECT_LT(last->cost.total, first.cost.total);
  EXPECT_EQ(static_cast<int>(stomp.history().size()), 16);
}

// Floating, the letter is placed on each path by its best rigid fit: turning the first joint
// turns the whole FK path about the base, which costs the pinned letter's distance and not the
// floating one's; the snapshot carries the placement it was measured against.
TEST(StompOptimizer, FloatingMeasuresThePathAgainstTheLetterFittedOntoIt) {
  const auto problem = letter(2, 4);
  StompSettings pinned;
  pinned.tracking_weight = -1.0;
  StompSettings floating = pinned;
  floating.floating = true;
  const StompOptimizer a(problem, pinned), b(problem, floating);
  Eigen::MatrixXd turned = a.q();
  turned.col(0).array() += 0.1;
  const double w = problem->cost.weights().w;
  const CostBreakdown pinned_start = a.evaluate(a.q()), pinned_turned = a.evaluate(turned);
  const CostBreakdown floating_start = b.evaluate(b.q()), floating_turned = b.evaluate(turned);
  EXPECT_GT(pinned_turned.ik, pinned_start.ik + 10.0 * w);
  EXPECT_NEAR(floating_turned.ik, floating_start.ik, 1e-3 * floating_start.ik);
  EXPECT_LE(floating_start.ik, pinned_start.ik);  // the fit is at least as close as the start
  EXPECT_NEAR(floating_start.dissimilarity * w, floating_start.ik * problem->cost.weights().v1,
              1e-9 * floating_start.ik);

  StompOptimizer c(problem, floating);
  const auto last = c.run();
  const Snapshot& first = *c.history().front();
  const Eigen::MatrixXd placed = (problem->X_H * first.T_WD.linear().transpose()).rowwise() +
                                 first.T_WD.translation().transpose();
  EXPECT_NEAR(w * (first.X_W - placed).rowwise().norm().sum(), first.cost.ik, 1e-9 * first.cost.ik);
  EXPECT_TRUE(location_to_transform(first.theta.theta_L).isApprox(first.T_WD, 1e-12));
  EXPECT_EQ(first.theta.theta_L[2], problem->theta0.theta_L[2]);  // z stays locked
  EXPECT_LT(last->cost.total, first.cost.total);
}

TEST(StompOptimizer, StepCostsSumToTheCostModelsTotal) {
  Scene scene = letter_scene(1, 2);
  scene.weights.joint_acceleration = 1e-3;
  scene.weights.v3 = 100;
  ViaPoint via;
  via.time = 1.0;
  via.position = Eigen::Vector3d(0.9, 0.3, 0.0);
  via.speed = 0.2;
  scene.via_points = {via};
  const auto problem = build_problem(scene);
  StompSettings settings;
  settings.tracking_weight = 7.0;
  const StompOptimizer stomp(problem, settings);
  const Eigen::MatrixXd& q = stomp.q();
  const int T = static_cast<int>(q.rows());

  Eigen::VectorXd local;
  const CostBreakdown c = stomp.evaluate(q, &local);
  ASSERT_EQ(local.size(), T);
  EXPECT_NEAR(local.sum(), c.total, 1e-9 * c.total);

  // The same terms through the problem's own CostModel on the FK path.
  Eigen::MatrixXd X_W(T, 3);
  for (int t = 0; t < T; ++t) {
    X_W.row(t) = end_pose(*problem->model, q.row(t).transpose()).translation().transpose();
  }
  const Eigen::Isometry3d T_WD0 = location_to_transform(problem->theta0.theta_L);
  const Eigen::MatrixXd X_D = (X_W.rowwise() - T_WD0.translation().transpose()) * T_WD0.linear();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(T);
  const CostBreakdown m = problem->cost.evaluate({problem->X_H, X_D, X_W, q, zero});
  EXPECT_NEAR(c.ik, 7.0 * (problem->X_H - X_D).rowwise().norm().sum(), 1e-9);
  EXPECT_NEAR(c.dissimilarity, m.dissimilarity, 1e-9);
  EXPECT_NEAR(c.collision, m.collision, 1e-9);
  EXPECT_NEAR(c.via_point, m.via_point, 1e-9);
  EXPECT_NEAR(c.joint_acceleration, m.joint_acceleration, 1e-9 * m.joint_acceleration);
  EXPECT_GT(c.collision, 0.0);
  EXPECT_GT(c.via_point, 0.0);
  EXPECT_GT(c.joint_acceleration, 0.0);
  // STOMP charges every term but the robot's limits (v4), which it cannot split per step.
  EXPECT_NEAR(c.total, c.ik + m.total - m.limits, 1e-9 * c.total);
}

TEST(StompOptimizer, PerStepUpdateClearsTheCollisionThatOneWeightPerRolloutCannot) {
  const auto problem = letter(12, 10);
  StompSettings settings;
  settings.sigma = 0.01;
  StompOptimizer per_step(problem, settings, 1);
  settings.per_step = false;
  StompOptimizer episodic(problem, settings, 1);
  const auto a = per_step.run();
  const auto b = episodic.run();
  const double start = per_step.history().front()->cost.collision;
  ASSERT_GT(start, 0.0);  // the letter crosses the forbidden circle
  EXPECT_LT(a->cost.collision, 0.1 * start);
  EXPECT_LT(a->cost.total, b->cost.total);
}

TEST(StompOptimizer, JointsStayInTheLimitsAndEndsFloat) {
  const auto problem = letter(5, 8);
  for (bool smooth : {false, true}) {
    StompSettings settings;
    settings.sigma = 0.5;  // large enough to hit the limits often
    settings.smooth_update = smooth;
    StompOptimizer stomp(problem, settings);
    const auto last = stomp.run();
    const Eigen::VectorXd lo = problem->model->lower_limits(), hi = problem->model->upper_limits();
    for (int t = 0; t < last->q.rows(); ++t) {
      for (int j = 0; j < last->q.cols(); ++j) {
        EXPECT_GE(last->q(t, j), lo[j] - 1e-12) << smooth;
        EXPECT_LE(last->q(t, j), hi[j] + 1e-12) << smooth;
      }
    }
    const Snapshot& first = *stomp.history().front();
    EXPECT_GT((last->q.row(0) - first.q.row(0)).norm(), 1e-4);  // clipped noise: the start moves
  }
}

TEST(StompOptimizer, SameResultForOneAndTwoThreads) {
  const auto problem = letter(4, 6);
  StompOptimizer a(problem, {}, 1), b(problem, {}, 2);
  EXPECT_EQ(a.run()->q, b.run()->q);
}

}  // namespace
}  // namespace isoemp
