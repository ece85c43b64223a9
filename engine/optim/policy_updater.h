#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

namespace isoemp {

// Episodic policy update: from the costs of K noisy roll-outs, the weights (non-negative,
// summing to one) with which the new parameters are the weighted mean of the samples.
class PolicyUpdater {
 public:
  virtual ~PolicyUpdater() = default;
  virtual Eigen::VectorXd weights(const Eigen::VectorXd& costs) const = 0;
  virtual std::string name() const = 0;
};

// PI^2: w_k ~ exp(-h (S_k - min S) / (max S - min S)).
class Pi2Updater : public PolicyUpdater {
 public:
  explicit Pi2Updater(double h = 10.0) : h_(h) {}
  Eigen::VectorXd weights(const Eigen::VectorXd& costs) const override;
  std::string name() const override { return "pi2"; }

 private:
  double h_;
};

// REPS: w_k ~ exp(-S_k / eta) with eta minimizing the dual
//   g(eta) = eta * epsilon + eta * log(mean_k exp(-(S_k - min S) / eta)),
// so that KL(w || uniform) = epsilon. g is convex in eta; it is minimized over log eta by a
// bracketing golden-section search, robust to any cost scale.
class RepsUpdater : public PolicyUpdater {
 public:
  explicit RepsUpdater(double epsilon = 0.5) : epsilon_(epsilon) {}
  Eigen::VectorXd weights(const Eigen::VectorXd& costs) const override;
  std::string name() const override { return "reps"; }
  // The temperature eta the last dual minimization would choose for these costs.
  double temperature(const Eigen::VectorXd& costs) const;

 private:
  double epsilon_;
};

// CMA-ES's recombination: the best half of the samples by rank, with weights
// ln((K + 1) / 2) - ln(rank) (cmaes_rank_weights); ties keep the sample order.
class CmaesUpdater : public PolicyUpdater {
 public:
  Eigen::VectorXd weights(const Eigen::VectorXd& costs) const override;
  std::string name() const override { return "cma-es"; }
};

}  // namespace isoemp
