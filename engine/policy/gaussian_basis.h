#pragma once

#include <Eigen/Core>

namespace isoemp {

// N normalized Gaussian basis functions over time steps 1..T (paper eq. 3):
//   psi_n(t) = exp(-(t - c_n)^2 / (2 h^2)),  Phi(t, n) = psi_n(t) / sum_m psi_m(t),
// with centres c_n evenly spread over [1, T] and h = width * (c_{n+1} - c_n). Normalizing
// makes the rows sum to one, so a constant offset of theta_S moves the whole trajectory.
class GaussianBasis {
 public:
  static constexpr double kDefaultWidth = 1.0;

  // Throws Error unless T >= 2, 1 <= N <= T and width > 0.
  GaussianBasis(int T, int N, double width = kDefaultWidth);

  int T() const { return static_cast<int>(Phi_.rows()); }
  int N() const { return static_cast<int>(Phi_.cols()); }
  double width() const { return width_; }
  const Eigen::MatrixXd& Phi() const { return Phi_; }  // T x N

  // theta_S = (Phi^T Phi + ridge I)^-1 Phi^T X_H (eq. 2), one column per Cartesian
  // dimension: X_H is T x D, the result N x D. The tiny ridge keeps wide bases stable.
  Eigen::MatrixXd fit(const Eigen::MatrixXd& X_H) const;
  // X_D = Phi theta_S (T x D).
  Eigen::MatrixXd reconstruct(const Eigen::MatrixXd& theta_S) const;
  // The same into X_D's storage: a roll-out's every call, allocation-free once X_D has its
  // size.
  void reconstruct(const Eigen::MatrixXd& theta_S, Eigen::MatrixXd& X_D) const;

 private:
  double width_;
  Eigen::MatrixXd Phi_;
  Eigen::MatrixXd fit_operator_;  // (Phi^T Phi + ridge I)^-1 Phi^T, N x T
};

}  // namespace isoemp
