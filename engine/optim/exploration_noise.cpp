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
    : settings_(settings) {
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

void ExplorationNoise::sample(std::mt19937_64& rng, LocationParameters& eps_L,
                              Eigen::MatrixXd& eps_S) const {
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < 6; ++i) {
    const double z = normal(rng);  // drawn even when locked: the stream stays the same
    eps_L[i] = settings_.locked[i] ? 0.0 : settings_.sigma_L[i] * z;
  }
  thread_local Eigen::MatrixXd z;  // per-thread scratch: sampling allocates nothing
  z.resize(shape_factor_.rows(), eps_S.cols());
  for (int c = 0; c < z.cols(); ++c) {
    for (int r = 0; r < z.rows(); ++r) z(r, c) = normal(rng);
  }
  eps_S.noalias() = shape_factor_ * z;
}

}  // namespace isoemp
