#include "optim/exploration_noise.h"

#include <cmath>

#include <Eigen/Cholesky>

namespace isoemp {

Eigen::MatrixXd ExplorationNoise::smooth_covariance(int N, bool clipped) {
  const int P = clipped ? N : 0;
  const int M = N + 2 * P;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(M, M);
  for (int i = 0; i < M; ++i) {
    A(i, i) = -2.0;
    if (i > 0) A(i, i - 1) = 1.0;
    if (i + 1 < M) A(i, i + 1) = 1.0;
  }
  const Eigen::MatrixXd R = A.transpose() * A;
  const Eigen::MatrixXd full = R.ldlt().solve(Eigen::MatrixXd::Identity(M, M));
  Eigen::MatrixXd block = full.block(P, P, N, N);
  block /= block.maxCoeff();
  return 0.5 * (block + block.transpose());  // exact symmetry for the Cholesky factor
}

ExplorationNoise::ExplorationNoise(int N, const ExplorationSettings& settings)
    : N_(N), settings_(settings) {
  shape_covariance_ = settings.sigma_S * settings.sigma_S * smooth_covariance(N, settings.clipped);
  if (settings.sigma_S > 0.0) {
    for (const LocalShapeNoise& local : settings.local) {
      const double centre = local.at * (N - 1);
      for (int n = 0; n < N; ++n) {
        const double u = (n - centre) / local.width;
        shape_covariance_(n, n) += std::pow(local.sigma * std::exp(-0.5 * u * u), 2);
      }
    }
    shape_factor_ = shape_covariance_.llt().matrixL();
  } else {
    shape_factor_ = Eigen::MatrixXd::Zero(N, N);
  }
}

void ExplorationNoise::draw_standard(std::mt19937_64& rng, Eigen::VectorXd& z) const {
  std::normal_distribution<double> normal(0.0, 1.0);
  // Location first, then the shape column by column: the stream stays the same whatever is
  // locked or frozen.
  for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = normal(rng);
}

void ExplorationNoise::map(const Eigen::VectorXd& y, LocationParameters& eps_L,
                           Eigen::MatrixXd& eps_S) const {
  for (int i = 0; i < 6; ++i) eps_L[i] = settings_.locked[i] ? 0.0 : settings_.sigma_L[i] * y[i];
  const Eigen::Index D = (y.size() - 6) / N_;
  eps_S.noalias() = shape_factor_ * Eigen::Map<const Eigen::MatrixXd>(y.data() + 6, N_, D);
}

std::vector<int> ExplorationNoise::active_dimensions(int D) const {
  std::vector<int> active;
  for (int i = 0; i < 6; ++i) {
    if (!settings_.locked[i] && settings_.sigma_L[i] > 0.0) active.push_back(i);
  }
  if (settings_.sigma_S > 0.0) {
    for (int i = 6; i < dimension(D); ++i) active.push_back(i);
  }
  return active;
}

void ExplorationNoise::sample(std::mt19937_64& rng, LocationParameters& eps_L,
                              Eigen::MatrixXd& eps_S) const {
  thread_local Eigen::VectorXd z;  // per-thread scratch: sampling allocates nothing
  z.resize(dimension(static_cast<int>(eps_S.cols())));
  draw_standard(rng, z);
  map(z, eps_L, eps_S);
}

}  // namespace isoemp
