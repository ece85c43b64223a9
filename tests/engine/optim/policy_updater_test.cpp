#include "optim/policy_updater.h"

#include <random>

#include <gtest/gtest.h>

namespace isoemp {
namespace {

// Episodic search on a shifted quadratic with the updater's weighted mean.
Eigen::Vector2d minimize(const PolicyUpdater& updater) {
  const Eigen::Vector2d optimum(1.5, -2.0);
  Eigen::Vector2d theta(-3.0, 4.0);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int K = 20;
  for (int update = 0; update < 300; ++update) {
    std::vector<Eigen::Vector2d> samples(K);
    Eigen::VectorXd costs(K);
    for (int k = 0; k < K; ++k) {
      samples[k] = theta + 0.3 * Eigen::Vector2d(normal(rng), normal(rng));
      costs[k] = 10.0 + (samples[k] - optimum).squaredNorm();
    }
    const Eigen::VectorXd w = updater.weights(costs);
    EXPECT_NEAR(w.sum(), 1.0, 1e-12);
    EXPECT_GE(w.minCoeff(), 0.0);
    theta.setZero();
    for (int k = 0; k < K; ++k) theta += w[k] * samples[k];
  }
  return theta - optimum;
}

TEST(PolicyUpdater, Pi2MinimizesAShiftedQuadratic) {
  EXPECT_LT(minimize(Pi2Updater(10.0)).norm(), 0.1);
}

TEST(PolicyUpdater, RepsMinimizesAShiftedQuadratic) {
  EXPECT_LT(minimize(RepsUpdater(0.5)).norm(), 0.1);
}

TEST(PolicyUpdater, RepsWeightsHaveKlDivergenceEpsilon) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> cost(0.0, 1000.0);
  for (double epsilon : {0.1, 0.5, 1.0}) {
    for (double scale : {1e-6, 1.0, 1e6}) {
      Eigen::VectorXd costs(30);
      for (int k = 0; k < 30; ++k) costs[k] = scale * cost(rng);
      const RepsUpdater reps(epsilon);
      const Eigen::VectorXd w = reps.weights(costs);
      double kl = 0.0;  // KL(w || uniform)
      for (int k = 0; k < 30; ++k) {
        if (w[k] > 0) kl += w[k] * std::log(w[k] * 30);
      }
      EXPECT_NEAR(kl, epsilon, 1e-4) << "epsilon " << epsilon << " scale " << scale;
    }
  }
}

TEST(PolicyUpdater, EqualCostsGiveUniformWeights) {
  const Eigen::VectorXd costs = Eigen::VectorXd::Constant(5, 3.0);
  for (const PolicyUpdater* u :
       std::initializer_list<const PolicyUpdater*>{new Pi2Updater, new RepsUpdater}) {
    EXPECT_LT((u->weights(costs).array() - 0.2).abs().maxCoeff(), 1e-12) << u->name();
    delete u;
  }
}

}  // namespace
}  // namespace isoemp
