#include "policy/gaussian_basis.h"

#include <cmath>
#include <cstddef>
#include <cstring>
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

namespace {

// Rows t .. t + 7 of D columns of X = Phi theta, each entry summed from zero over n in order:
// 2 D accumulators of four rows, each Phi load shared by the D columns. GCC's vectors, so
// that the AVX2 clone uses its full width (Eigen picks its packets at compile time).
typedef double FourRows __attribute__((vector_size(32)));
template <int D>
[[gnu::always_inline]] inline void sum_eight_rows(const double* Phi, const double* theta, int T,
                                                  int N, int t, double* X) {
  FourRows sum[D][2] = {};
  for (int n = 0; n < N; ++n) {
    FourRows low, high;
    std::memcpy(&low, Phi + static_cast<std::ptrdiff_t>(n) * T + t, sizeof low);
    std::memcpy(&high, Phi + static_cast<std::ptrdiff_t>(n) * T + t + 4, sizeof high);
    for (int d = 0; d < D; ++d) {
      const double w = theta[static_cast<std::ptrdiff_t>(d) * N + n];
      sum[d][0] += low * w;
      sum[d][1] += high * w;
    }
  }
  for (int d = 0; d < D; ++d) {
    double* const x = X + static_cast<std::ptrdiff_t>(d) * T + t;
    std::memcpy(x, &sum[d][0], sizeof sum[d][0]);
    std::memcpy(x + 4, &sum[d][1], sizeof sum[d][1]);
  }
}

// X (T x D) = Phi (T x N) theta (N x D), column-major storage, each entry summed from zero
// over n in order. A free function: Clang 14 emits no callable symbol for a cloned member.
ISOEMP_AVX2_CLONE
void basis_product(const double* Phi, const double* theta, int T, int N, int D, double* X) {
  int t = 0;
  for (; t + 8 <= T; t += 8) {
    if (D == 3) {  // Cartesian: every roll-out
      sum_eight_rows<3>(Phi, theta, T, N, t, X);
    } else {
      for (int d = 0; d < D; ++d) {
        sum_eight_rows<1>(Phi, theta + static_cast<std::ptrdiff_t>(d) * N, T, N, t,
                          X + static_cast<std::ptrdiff_t>(d) * T);
      }
    }
  }
  for (; t < T; ++t) {
    for (int d = 0; d < D; ++d) {
      double sum = 0.0;
      for (int n = 0; n < N; ++n) {
        sum += Phi[static_cast<std::ptrdiff_t>(n) * T + t] *
               theta[static_cast<std::ptrdiff_t>(d) * N + n];
      }
      X[static_cast<std::ptrdiff_t>(d) * T + t] = sum;
    }
  }
}

}  // namespace

// Summed as Eigen's matrix product kernel sums up to three columns (each entry from zero over
// n in order, for N within its depth block of a few hundred): the same bits as Phi * theta_S
// had for every roll-out. Eigen's product copied (packed) all of Phi at every call: 4 % of a
// golf_lwr4 run, now 2 %.
void GaussianBasis::reconstruct(const Eigen::MatrixXd& theta_S, Eigen::MatrixXd& X_D) const {
  if (theta_S.rows() != N()) {
    throw Error("basis: expected " + std::to_string(N()) + " weights a column, got " +
                std::to_string(theta_S.rows()));
  }
  if (&X_D == &theta_S) {  // resizing X_D would lose the weights
    X_D = reconstruct(theta_S);
    return;
  }
  X_D.resize(T(), theta_S.cols());
  basis_product(Phi_.data(), theta_S.data(), T(), N(), static_cast<int>(theta_S.cols()),
                X_D.data());
}

Eigen::MatrixXd GaussianBasis::reconstruct(const Eigen::MatrixXd& theta_S) const {
  Eigen::MatrixXd X_D;
  reconstruct(theta_S, X_D);
  return X_D;
}

}  // namespace isoemp
