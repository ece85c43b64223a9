#include "optim/via_point_projection.h"

#include <vector>

#include <gtest/gtest.h>

#include "cost/via_point_outcome.h"
#include "optim/exploration_noise.h"
#include "optim/isoemp_optimizer.h"
#include "policy/gaussian_basis.h"
#include "policy/location_transform.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

struct Fixture {
  GaussianBasis basis{100, 12};
  Eigen::MatrixXd metric = ExplorationNoise::smooth_covariance(12, true);
  Eigen::MatrixXd theta_S = Eigen::MatrixXd::Random(12, 3);
  Eigen::Isometry3d T_WD =
      location_to_transform((LocationParameters() << 0.4, -0.2, 0.1, 0.3, -0.2, 1.1).finished());
};

ViaPoint via_at(double time, const Eigen::Vector3d& p) {
  ViaPoint v;
  v.time = time;
  v.position = p;
  return v;
}

Eigen::Vector3d in_W(const Fixture& s, const Eigen::MatrixXd& theta_S, int t) {
  const Eigen::MatrixXd X_D = s.basis.reconstruct(theta_S);
  return s.T_WD * Eigen::Vector3d(X_D.row(t).transpose());
}

TEST(ViaPointProjection, TheAdaptedTrajectoryPassesEveryViaPointExactly) {
  Fixture s;
  const double dt = 0.01;
  const std::vector<ViaPoint> vias = {via_at(0.30, {0.6, 0.0, 0.05}),
                                      via_at(0.71, {0.2, 0.3, 0.4})};
  const ViaPointProjection projection(s.basis.Phi(), s.metric, vias, dt);
  Eigen::MatrixXd theta = s.theta_S;
  projection.apply(s.T_WD, theta);
  EXPECT_LT((in_W(s, theta, 30) - vias[0].position).norm(), 1e-12);
  EXPECT_LT((in_W(s, theta, 71) - vias[1].position).norm(), 1e-12);
  // A second application changes nothing: it is a projection.
  Eigen::MatrixXd again = theta;
  projection.apply(s.T_WD, again);
  EXPECT_LT((again - theta).norm(), 1e-12);
}

TEST(ViaPointProjection, TakesTheSmallestStepInTheNoisesMetric) {
  // Among all shapes that pass the point, the projection is the closest to the start in the
  // Sigma^-1 norm: any other step that meets the constraint is longer.
  Fixture s;
  const ViaPoint via = via_at(0.5, {0.3, 0.1, 0.2});
  const ViaPointProjection projection(s.basis.Phi(), s.metric, {via}, 0.01);
  Eigen::MatrixXd theta = s.theta_S;
  projection.apply(s.T_WD, theta);
  const Eigen::MatrixXd step = theta - s.theta_S;
  const Eigen::MatrixXd inv = s.metric.inverse();
  const double length = (step.transpose() * inv * step).trace();
  const Eigen::RowVectorXd phi = s.basis.Phi().row(50);
  for (int k = 0; k < 20; ++k) {
    // A step along the constraint's null space added to ours still meets it.
    Eigen::MatrixXd other = Eigen::MatrixXd::Random(12, 3);
    const Eigen::VectorXd n = phi.transpose() / phi.squaredNorm();
    other -= n * (phi * other);
    ASSERT_LT((phi * other).norm(), 1e-12);
    const Eigen::MatrixXd longer = step + 0.1 * other;
    EXPECT_GT((longer.transpose() * inv * longer).trace(), length);
  }
  // And the step is smooth: it moves neighbouring weights together, as the noise does.
  EXPECT_GT(step.col(0).cwiseAbs().minCoeff(), 0.2 * step.col(0).cwiseAbs().maxCoeff());
}

TEST(ViaPointProjection, WithoutViaPointsLeavesTheShape) {
  Fixture s;
  const ViaPointProjection projection(s.basis.Phi(), s.metric, {}, 0.01);
  EXPECT_TRUE(projection.empty());
  Eigen::MatrixXd theta = s.theta_S;
  projection.apply(s.T_WD, theta);
  EXPECT_EQ(theta, s.theta_S);
}

TEST(ViaPointProjection, TwoPointsAtOneStepGetTheirMiddle) {
  Fixture s;
  const std::vector<ViaPoint> vias = {via_at(0.4, {0.0, 0.0, 0.0}), via_at(0.4, {0.2, 0.0, 0.0})};
  const ViaPointProjection projection(s.basis.Phi(), s.metric, vias, 0.01);
  Eigen::MatrixXd theta = s.theta_S;
  projection.apply(s.T_WD, theta);
  EXPECT_LT((in_W(s, theta, 40) - Eigen::Vector3d(0.1, 0.0, 0.0)).norm(), 1e-9);
}

// The headline: the README's main job meets its via-point, the ball, on the robot's FK path,
// at every seed tried, without giving up the IK. Before via-points were constrained it
// passed 12 to 15 cm from the ball at these seeds.
TEST(ViaPointProjection, MainJobHitsTheBallAtSeveralSeeds) {
  Scene scene = load_scene(test::asset("scenes/golf_lwr4.json"));
#ifdef ISOEMP_TEST_UNDER_SANITIZER
  const std::vector<std::uint64_t> seeds = {4};  // the same code; seed 1 is the Timing tests'
#else
  const std::vector<std::uint64_t> seeds = {1, 4, 7};
#endif
  for (std::uint64_t seed : seeds) {
    scene.optimizer.seed = seed;
    const auto problem = build_problem(scene);
    IsoempOptimizer optimizer(problem);
    optimizer.run();
    const Snapshot& result = *optimizer.result();
    const std::vector<ViaPointOutcome> outcomes =
        via_point_outcomes(problem->cost.via_points(), *problem->model, result.q, problem->dt, {});
    ASSERT_EQ(outcomes.size(), 1u);
    EXPECT_TRUE(outcomes[0].met) << "seed " << seed << ": missed by " << outcomes[0].miss_m;
    EXPECT_LT(outcomes[0].miss_m, 0.005) << "seed " << seed;
    EXPECT_LT(result.e.mean(), 1e-3) << "seed " << seed;
  }
}

}  // namespace
}  // namespace isoemp
