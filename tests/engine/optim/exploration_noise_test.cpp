#include "optim/exploration_noise.h"

#include <cmath>

#include <gtest/gtest.h>

#include "policy/gaussian_basis.h"

namespace isoemp {
namespace {

TEST(ExplorationNoise, SamplesMatchTheAnalyticCovariance) {
  ExplorationSettings settings;
  settings.sigma_S = 0.05;
  settings.sigma_L << 0.1, 0.2, 0.3, 0.01, 0.02, 0.03;
  const int N = 8;
  const ExplorationNoise noise(N, settings);
  std::mt19937_64 rng(1);
  const int samples = 40000;
  Eigen::MatrixXd shape_sum = Eigen::MatrixXd::Zero(N, N);
  Eigen::VectorXd location_sq = Eigen::VectorXd::Zero(6);
  LocationParameters eps_L;
  Eigen::MatrixXd eps_S(N, 3);
  for (int i = 0; i < samples; ++i) {
    noise.sample(rng, eps_L, eps_S);
    for (int d = 0; d < 3; ++d) shape_sum += eps_S.col(d) * eps_S.col(d).transpose();
    location_sq += eps_L.cwiseAbs2();
  }
  const Eigen::MatrixXd empirical = shape_sum / (3.0 * samples);
  const double peak = noise.shape_covariance().maxCoeff();
  EXPECT_NEAR(peak, 0.05 * 0.05, 1e-15);
  EXPECT_LT((empirical - noise.shape_covariance()).cwiseAbs().maxCoeff(), 0.03 * peak);
  const Eigen::VectorXd expected = settings.sigma_L.cwiseAbs2();
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(location_sq[i] / samples, expected[i], 0.03 * expected[i]);
}

TEST(ExplorationNoise, ClippedEndsFloatWhileUnclippedEndsArePinned) {
  const Eigen::MatrixXd clipped = ExplorationNoise::smooth_covariance(20, true);
  const Eigen::MatrixXd pinned = ExplorationNoise::smooth_covariance(20, false);
  EXPECT_NEAR(clipped.maxCoeff(), 1.0, 1e-12);
  EXPECT_NEAR(pinned.maxCoeff(), 1.0, 1e-12);
  EXPECT_GT(std::sqrt(clipped(0, 0)), 0.8);
  EXPECT_GT(std::sqrt(clipped(19, 19)), 0.8);
  EXPECT_LT(std::sqrt(pinned(0, 0)), 0.2);
  // Smooth: neighbouring weights are strongly correlated.
  EXPECT_GT(clipped(9, 10) / std::sqrt(clipped(9, 9) * clipped(10, 10)), 0.99);
}

TEST(ExplorationNoise, LockedComponentsAndZeroShapeSigmaNeverMove) {
  ExplorationSettings settings;
  settings.sigma_L = LocationParameters::Constant(0.1);
  settings.locked[5] = true;
  settings.sigma_S = 0.0;
  const ExplorationNoise noise(5, settings);
  std::mt19937_64 rng(3);
  LocationParameters eps_L;
  Eigen::MatrixXd eps_S(5, 3);
  for (int i = 0; i < 100; ++i) {
    noise.sample(rng, eps_L, eps_S);
    EXPECT_EQ(eps_L[5], 0.0);
    EXPECT_EQ(eps_S.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_NE(eps_L[0], 0.0);
  }
}

TEST(ExplorationNoise, LocalNoiseLetsTheSpeedChangeAroundItsMoment) {
  const int T = 361, N = 41, at_step = 243;  // on weight 27
  ExplorationSettings smooth;
  smooth.sigma_S = 0.02;
  ExplorationSettings local = smooth;
  local.local.push_back({at_step / (T - 1.0), 0.05, 1.5});
  const ExplorationNoise a(N, smooth), b(N, local);
  // Independent variance added on the diagonal only, centred on its weight.
  const Eigen::MatrixXd added = b.shape_covariance() - a.shape_covariance();
  const int centre = static_cast<int>(std::lround(at_step / (T - 1.0) * (N - 1)));
  EXPECT_NEAR(added.diagonal().maxCoeff(), added(centre, centre), 1e-15);
  EXPECT_NEAR(added(centre, centre), 0.05 * 0.05, 1e-15);
  EXPECT_LT(added(0, 0), 1e-12);
  EXPECT_EQ((added - Eigen::MatrixXd(added.diagonal().asDiagonal())).cwiseAbs().maxCoeff(), 0.0);
  // The shape's velocity at that step (per unit time step) varies many times more.
  const GaussianBasis basis(T, N);
  const Eigen::RowVectorXd d = basis.Phi().row(at_step + 1) - basis.Phi().row(at_step - 1);
  const double sd_smooth = std::sqrt(d * a.shape_covariance() * d.transpose());
  const double sd_local = std::sqrt(d * b.shape_covariance() * d.transpose());
  EXPECT_GT(sd_local, 10 * sd_smooth);
  // Frozen stays frozen.
  local.sigma_S = 0.0;
  const ExplorationNoise frozen(N, local);
  EXPECT_EQ(frozen.shape_covariance().cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace isoemp
