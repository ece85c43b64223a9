#include "policy/gaussian_basis.h"

#include <cmath>
#include <string>

#include <Eigen/Cholesky>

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
  return Phi_ * theta_S;
}

}  // namespace isoemp
