#include "optim/search_distribution.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace isoemp {

Eigen::VectorXd cmaes_rank_weights(int lambda) {
  const int mu = std::max(1, lambda / 2);
  Eigen::VectorXd w(mu);
  for (int i = 0; i < mu; ++i) w[i] = std::log((lambda + 1) / 2.0) - std::log(i + 1.0);
  return w / w.sum();
}

SearchDistribution::SearchDistribution(int dimension, std::vector<int> active,
                                       const OptimizerSettings& settings)
    : dimension_(dimension), active_(std::move(active)), settings_(settings) {
  adapts_ =
      settings.method == UpdaterMethod::kCmaes || settings.covariance == CovarianceUpdate::kAdapted;
  const int n = static_cast<int>(active_.size());
  C_ = Eigen::MatrixXd::Identity(n, n);
  B_ = Eigen::MatrixXd::Identity(n, n);
  sqrt_D_ = Eigen::VectorXd::Ones(n);
  p_sigma_ = Eigen::VectorXd::Zero(n);
  p_c_ = Eigen::VectorXd::Zero(n);
}

bool SearchDistribution::same_structure(int dimension, const std::vector<int>& active,
                                        const OptimizerSettings& settings) const {
  return dimension == dimension_ && active == active_ && settings.method == settings_.method &&
         settings.covariance == settings_.covariance;
}

void SearchDistribution::sample(std::mt19937_64& rng, Eigen::VectorXd& z,
                                Eigen::VectorXd& y) const {
  z.resize(dimension_);
  y.resize(dimension_);
  std::normal_distribution<double> normal(0.0, 1.0);
  if (!adapts_) {
    // The paper's stream: every coordinate drawn in order, locked or not.
    for (int i = 0; i < dimension_; ++i) z[i] = normal(rng);
    y = s_ * z;
    return;
  }
  const int n = static_cast<int>(active_.size());
  z.setZero();
  Eigen::VectorXd u(n);
  for (int i = 0; i < n; ++i) u[i] = normal(rng);
  const Eigen::VectorXd v = s_ * (B_ * sqrt_D_.cwiseProduct(u));
  y.setZero();
  for (int i = 0; i < n; ++i) {
    z[active_[i]] = u[i];
    y[active_[i]] = v[i];
  }
}

void SearchDistribution::decompose() {
  C_ = 0.5 * (C_ + C_.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C_);
  B_ = eig.eigenvectors();
  sqrt_D_ = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
}

void SearchDistribution::update(const std::vector<Eigen::VectorXd>& z,
                                const std::vector<Eigen::VectorXd>& y, const Eigen::VectorXd& w) {
  const int K = static_cast<int>(y.size());
  const int n = static_cast<int>(active_.size());
  const double floor = settings_.min_sigma_fraction;
  if (!adapts_ || n == 0) {
    s_ = std::max(s_ * settings_.decay, floor);
    return;
  }
  // The steps in units of the current scale, on the active coordinates.
  Eigen::MatrixXd Y(n, K), Z(n, K);
  for (int k = 0; k < K; ++k) {
    for (int i = 0; i < n; ++i) {
      Y(i, k) = y[k][active_[i]] / s_;
      Z(i, k) = z[k][active_[i]];
    }
  }

  if (settings_.method != UpdaterMethod::kCmaes) {
    // Weighted maximum likelihood of the steps around the old mean, blended in.
    const double eta = settings_.covariance_rate;
    C_ = (1.0 - eta) * C_ + eta * (Y * w.asDiagonal() * Y.transpose());
    decompose();
    // Keep every direction's std-dev (s sqrt(lambda)) within [floor, s].
    const double lo = std::pow(floor / s_, 2);
    const Eigen::VectorXd D = (sqrt_D_.array().square().max(std::min(lo, 1.0)).min(1.0)).matrix();
    C_ = B_ * D.asDiagonal() * B_.transpose();
    sqrt_D_ = D.cwiseSqrt();
    s_ = std::max(s_ * settings_.decay, floor);
    return;
  }

  // CMA-ES (Hansen, "The CMA Evolution Strategy: A Tutorial", 2016, eqs. 41-47), c_m = 1.
  const double mu_eff = 1.0 / w.squaredNorm();
  const double c_sigma = (mu_eff + 2.0) / (n + mu_eff + 5.0);
  const double d_sigma =
      1.0 + 2.0 * std::max(0.0, std::sqrt((mu_eff - 1.0) / (n + 1.0)) - 1.0) + c_sigma;
  const double c_c = (4.0 + mu_eff / n) / (n + 4.0 + 2.0 * mu_eff / n);
  const double c_1 = 2.0 / ((n + 1.3) * (n + 1.3) + mu_eff);
  const double c_mu =
      std::min(1.0 - c_1, 2.0 * (mu_eff - 2.0 + 1.0 / mu_eff) / ((n + 2.0) * (n + 2.0) + mu_eff));
  const double chi_n = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));

  const Eigen::VectorXd y_w = Y * w;  // the mean's step in units of sigma
  const Eigen::VectorXd z_w = Z * w;  // C^-1/2 y_w = B z_w
  p_sigma_ =
      (1.0 - c_sigma) * p_sigma_ + std::sqrt(c_sigma * (2.0 - c_sigma) * mu_eff) * (B_ * z_w);
  ++generation_;
  const double ps_norm = p_sigma_.norm();
  const bool h_sigma = ps_norm / std::sqrt(1.0 - std::pow(1.0 - c_sigma, 2.0 * generation_)) <
                       (1.4 + 2.0 / (n + 1.0)) * chi_n;
  p_c_ = (1.0 - c_c) * p_c_ + (h_sigma ? std::sqrt(c_c * (2.0 - c_c) * mu_eff) : 0.0) * y_w;
  const double delta = h_sigma ? 0.0 : c_c * (2.0 - c_c);
  C_ = (1.0 - c_1 - c_mu + c_1 * delta) * C_ + c_1 * (p_c_ * p_c_.transpose()) +
       c_mu * (Y * w.asDiagonal() * Y.transpose());
  decompose();
  s_ *= std::exp(std::min(1.0, (c_sigma / d_sigma) * (ps_norm / chi_n - 1.0)));
}

}  // namespace isoemp
