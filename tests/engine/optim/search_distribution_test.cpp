#include "optim/search_distribution.h"

#include <gtest/gtest.h>

#include "optim/exploration_noise.h"
#include "optim/policy_updater.h"
#include "optim/rollout.h"

namespace isoemp {
namespace {

std::vector<int> all(int n) {
  std::vector<int> v(n);
  for (int i = 0; i < n; ++i) v[i] = i;
  return v;
}

TEST(SearchDistribution, FixedCovarianceDrawsThePapersStreamScaledByTheDecay) {
  OptimizerSettings o;
  o.method = UpdaterMethod::kReps;
  o.decay = 0.5;
  o.min_sigma_fraction = 0.2;
  SearchDistribution d(12, all(12), o);
  ExplorationSettings es;
  es.sigma_L.setConstant(0.1);
  es.sigma_S = 0.02;
  const ExplorationNoise noise(2, es);  // 6 + 2 x 3 = 12 coordinates
  Eigen::VectorXd z, y, reference(12);
  std::mt19937_64 a(7), b(7);
  d.sample(a, z, y);
  noise.draw_standard(b, reference);
  EXPECT_EQ(y, reference);
  const std::vector<Eigen::VectorXd> zs{z}, ys{y};
  d.update(zs, ys, Eigen::VectorXd::Ones(1));
  EXPECT_DOUBLE_EQ(d.scale(), 0.5);
  d.update(zs, ys, Eigen::VectorXd::Ones(1));
  d.update(zs, ys, Eigen::VectorXd::Ones(1));
  EXPECT_DOUBLE_EQ(d.scale(), 0.2);  // the floor
}

TEST(SearchDistribution, AdaptedCovarianceShrinksTowardsTheSelectedSpreadWithinItsBounds) {
  OptimizerSettings o;
  o.method = UpdaterMethod::kReps;
  o.decay = 1.0;
  o.min_sigma_fraction = 0.1;
  o.covariance = CovarianceUpdate::kAdapted;
  o.covariance_rate = 1.0;
  const std::vector<int> active = {0, 2};  // coordinate 1 is locked
  SearchDistribution d(3, active, o);
  // Samples spread along coordinate 0 only: the adapted variance of 2 hits the floor, 0's
  // stays below 1.
  std::vector<Eigen::VectorXd> z(4, Eigen::VectorXd::Zero(3)), y(4, Eigen::VectorXd::Zero(3));
  const double along[] = {0.5, -0.5, 0.3, -0.3};
  for (int k = 0; k < 4; ++k) y[k][0] = z[k][0] = along[k];
  d.update(z, y, Eigen::VectorXd::Constant(4, 0.25));
  const Eigen::MatrixXd& C = d.covariance();
  EXPECT_NEAR(C(0, 0), 0.17, 1e-12);  // the weighted mean of the squares
  EXPECT_NEAR(C(1, 1), 0.01, 1e-12);  // the floor, 0.1^2
  std::mt19937_64 rng(3);
  Eigen::VectorXd zz, yy;
  d.sample(rng, zz, yy);
  EXPECT_EQ(yy[1], 0.0);  // inactive coordinates never move
  EXPECT_NE(yy[0], 0.0);
}

// CMA-ES as specified minimizes a badly scaled quadratic in a few hundred generations.
TEST(SearchDistribution, CmaesMinimizesAnIllConditionedQuadratic) {
  const int n = 8, lambda = 12;
  OptimizerSettings o;
  o.method = UpdaterMethod::kCmaes;
  SearchDistribution d(n, all(n), o);
  const CmaesUpdater updater;
  Eigen::VectorXd m = Eigen::VectorXd::Constant(n, 3.0);
  auto f = [&](const Eigen::VectorXd& x) {
    double s = 0.0;
    for (int i = 0; i < n; ++i)
      s += std::pow(100.0, static_cast<double>(i) / (n - 1)) * x[i] * x[i];
    return s;
  };
  const double start = f(m);
  for (int g = 0; g < 400; ++g) {
    std::vector<Eigen::VectorXd> z(lambda), y(lambda);
    Eigen::VectorXd costs(lambda);
    for (int k = 0; k < lambda; ++k) {
      std::mt19937_64 rng(derive_seed(5, g, k));
      d.sample(rng, z[k], y[k]);
      costs[k] = f(m + y[k]);
    }
    const Eigen::VectorXd w = updater.weights(costs);
    for (int k = 0; k < lambda; ++k) m += w[k] * y[k];
    d.update(z, y, w);
  }
  EXPECT_LT(f(m), 1e-8 * start);
  EXPECT_LT(d.scale(), 1e-2);  // the step size shrank with the distance to the optimum
}

TEST(CmaesUpdater, RankWeightsGoToTheBestHalf) {
  const Eigen::VectorXd costs = (Eigen::VectorXd(6) << 5, 1, 4, 0, 3, 2).finished();
  const Eigen::VectorXd w = CmaesUpdater().weights(costs);
  EXPECT_NEAR(w.sum(), 1.0, 1e-12);
  EXPECT_GT(w[3], w[1]);
  EXPECT_GT(w[1], w[5]);
  EXPECT_GT(w[5], 0.0);
  EXPECT_EQ(w[0], 0.0);
  EXPECT_EQ(w[2], 0.0);
  EXPECT_EQ(w[4], 0.0);
}

}  // namespace
}  // namespace isoemp
