#include "policy/gaussian_basis.h"

#include <cmath>
#include <string>

#include <Eigen/Cholesky>

#include "common/cpu_dispatch.h"
#include "common/error.h"

namespace isoemp {
namespace {
constexpr double kRidge = 1e-9;
}

GaussianBasis::GaussianBasis(int T, int N, double width) : width_(width) {
  if (T < 2)
    throw Error("basis: the demonstration needs at least 2 samples, got " + std::to_string(T));
  if (N < 1 || N > T) {
    throw Error("shape.basis: expected 1 to " + std::to_string(T) +
                " basis functions (the sample count), got " + std::to_string(N));
  }
  if (!(width > 0.0)) throw Error("shape.width: expected a number > 0");
  Phi_.resize(T, N);
  const double spacing = N > 1 ? static_cast<double>(T - 1) / (N - 1) : static_cast<double>(T);
  const double h = width * spacing;
  for (int t = 0; t < T; ++t) {
    double sum = 0.0;
    for (int n = 0; n < N; ++n) {
      const double c = N > 1 ? n * spacing : 0.5 * (T - 1);
      const double d = (t - c) / h;
      Phi_(t, n) = std::exp(-0.5 * d * d);
      sum += Phi_(t, n);
    }
    Phi_.row(t) /= sum;
  }
  Eigen::MatrixXd gram = Phi_.transpose() * Phi_;
  gram.diagonal().array() += kRidge;
  fit_operator_ = gram.ldlt().solve(Phi_.transpose());
}

Eigen::MatrixXd GaussianBasis::fit(const Eigen::MatrixXd& X_H) const {
  if (X_H.rows() != T()) {
    throw Error("basis: expected " + std::to_string(T()) + " samples, got " +
                std::to_string(X_H.rows()));
  }
  return fit_operator_ * X_H;
}

Eigen::MatrixXd GaussianBasis::reconstruct(const Eigen::MatrixXd& theta_S) const {
  Eigen::MatrixXd X_D;
  reconstruct(theta_S, X_D);
  return X_D;
}

// Each X_D(t, d) summed from zero over n in order, as Eigen's matrix product kernel sums it
// (the same bits), eight rows at a time in registers for every column d. Eigen's product
// copied (packed) all of Phi at every call: 4 % of a golf_lwr4 run.
ISOEMP_AVX2_CLONE
void GaussianBasis::reconstruct(const Eigen::MatrixXd& theta_S, Eigen::MatrixXd& X_D) const {
  if (theta_S.rows() != N()) {
    throw Error("basis: expected " + std::to_string(N()) + " weights a column, got " +
                std::to_string(theta_S.rows()));
  }
  const int T = this->T(), N = this->N();
  const int D = static_cast<int>(theta_S.cols());
  X_D.resize(T, D);
  constexpr int kRows = 8;
  using Block = Eigen::Matrix<double, kRows, 1>;
  const double* const Phi = Phi_.data();
  const double* const theta = theta_S.data();
  double* const X = X_D.data();
  int t = 0;
  for (; t + kRows <= T; t += kRows) {
    for (int d = 0; d < D; ++d) {
      Block sum = Block::Zero();
      for (int n = 0; n < N; ++n) {
        sum += Eigen::Map<const Block>(Phi + static_cast<Eigen::Index>(n) * T + t) *
               theta[static_cast<Eigen::Index>(d) * N + n];
      }
      Eigen::Map<Block>(X + static_cast<Eigen::Index>(d) * T + t) = sum;
    }
  }
  for (; t < T; ++t) {
    for (int d = 0; d < D; ++d) {
      double sum = 0.0;
      for (int n = 0; n < N; ++n) {
        sum +=
            Phi[static_cast<Eigen::Index>(n) * T + t] * theta[static_cast<Eigen::Index>(d) * N + n];
      }
      X[static_cast<Eigen::Index>(d) * T + t] = sum;
    }
  }
}

}  // namespace isoemp
