#include "optim/policy_updater.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "optim/search_distribution.h"

namespace isoemp {
namespace {

Eigen::VectorXd uniform(int K) { return Eigen::VectorXd::Constant(K, 1.0 / K); }

// exp(-(S - min) / eta), normalized; computed shifted so that it never underflows to 0/0.
Eigen::VectorXd softmin(const Eigen::VectorXd& costs, double eta) {
  const double lo = costs.minCoeff();
  Eigen::VectorXd w = (-(costs.array() - lo) / eta).exp();
  return w / w.sum();
}

}  // namespace

Eigen::VectorXd Pi2Updater::weights(const Eigen::VectorXd& costs) const {
  const double lo = costs.minCoeff();
  const double hi = costs.maxCoeff();
  if (!(hi - lo > 0.0)) return uniform(static_cast<int>(costs.size()));
  Eigen::VectorXd w = (-h_ * (costs.array() - lo) / (hi - lo)).exp();
  return w / w.sum();
}

double RepsUpdater::temperature(const Eigen::VectorXd& costs) const {
  const double lo = costs.minCoeff();
  const double range = costs.maxCoeff() - lo;
  const int K = static_cast<int>(costs.size());
  auto dual = [&](double log_eta) {
    const double eta = std::exp(log_eta);
    const double mean = (-(costs.array() - lo) / eta).exp().sum() / K;
    return eta * epsilon_ + eta * std::log(mean);
  };
  // g is convex in eta; search log eta over a bracket spanning far beyond the cost range.
  double a = std::log(range * 1e-8);
  double b = std::log(range * 1e8);
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - ratio * (b - a);
  double d = a + ratio * (b - a);
  double fc = dual(c);
  double fd = dual(d);
  for (int i = 0; i < 200 && b - a > 1e-10; ++i) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - ratio * (b - a);
      fc = dual(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + ratio * (b - a);
      fd = dual(d);
    }
  }
  return std::exp(0.5 * (a + b));
}

Eigen::VectorXd RepsUpdater::weights(const Eigen::VectorXd& costs) const {
  const double range = costs.maxCoeff() - costs.minCoeff();
  if (!(range > 0.0)) return uniform(static_cast<int>(costs.size()));
  return softmin(costs, temperature(costs));
}

Eigen::VectorXd CmaesUpdater::weights(const Eigen::VectorXd& costs) const {
  const int K = static_cast<int>(costs.size());
  std::vector<int> order(K);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return costs[a] < costs[b]; });
  const Eigen::VectorXd rank = cmaes_rank_weights(K);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(K);
  for (int r = 0; r < rank.size(); ++r) w[order[r]] = rank[r];
  return w;
}

}  // namespace isoemp
