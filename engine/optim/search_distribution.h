#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>

#include "optim/problem.h"

namespace isoemp {

// The distribution of exploration steps in the whitened coordinates of ExplorationNoise:
// y ~ N(0, s^2 C), mapped to theta-space by ExplorationNoise::map, so that every step keeps
// the smooth (A^T A)^-1 shape of eq. 8 whatever s and C become.
// - fixed (the paper's): C = I, s decays by `decay` per update down to `min_sigma_fraction`;
// - adapted: after each update C moves towards the weighted maximum-likelihood estimate of
//   the samples' covariance (the REPS / PI^2 weights; dmpbbo's CovarAdaptation), its
//   eigenvalues kept within [min_sigma_fraction^2, 1]; s decays as above;
// - CMA-ES: C, s (sigma) and the evolution paths follow Hansen's tutorial (2016), with the
//   updater's rank weights.
// Only the active coordinates (ExplorationNoise::active_dimensions) are adapted; the others
// map to zero anyway. Draws depend only on the generator passed in, and updates are
// sequential, so results are the same for any thread count.
class SearchDistribution {
 public:
  // `active`: the whitened coordinates that move anything; `dimension`: all of them.
  SearchDistribution(int dimension, std::vector<int> active, const OptimizerSettings& settings);

  // One step: z (dimension()) standard normal, y = s B sqrt(D) z scattered to the active
  // coordinates (z drawn over all coordinates, as ExplorationNoise::draw_standard, when C = I).
  void sample(std::mt19937_64& rng, Eigen::VectorXd& z, Eigen::VectorXd& y) const;
  // After the mean moved by sum_i w_i y_i: adapts s, C and the paths from the update's
  // steps y_i, their normals z_i and the weights w (summing to one).
  void update(const std::vector<Eigen::VectorXd>& z, const std::vector<Eigen::VectorXd>& y,
              const Eigen::VectorXd& weights);

  // Whether a distribution for these arguments would adapt the same coordinates the same way
  // (then set_settings carries the reached state over to a changed problem).
  bool same_structure(int dimension, const std::vector<int>& active,
                      const OptimizerSettings& settings) const;
  // Decay, floor and rates from now on; the scale and covariance reached stay.
  void set_settings(const OptimizerSettings& settings) { settings_ = settings; }

  int dimension() const { return dimension_; }
  // The overall step size s (1 at the start): the decayed scale, or CMA-ES's sigma.
  double scale() const { return s_; }
  // The covariance of the active coordinates, C (identity unless adapted).
  const Eigen::MatrixXd& covariance() const { return C_; }

 private:
  void decompose();  // B, sqrt(D) of C

  int dimension_;
  std::vector<int> active_;
  OptimizerSettings settings_;
  bool adapts_;  // C is not the identity
  double s_ = 1.0;
  Eigen::MatrixXd C_, B_;
  Eigen::VectorXd sqrt_D_;
  // CMA-ES only.
  Eigen::VectorXd p_sigma_, p_c_;
  int generation_ = 0;
};

// CMA-ES's default recombination weights for lambda samples (Hansen's tutorial eq. 49, the
// positive half): w_i ~ ln((lambda + 1) / 2) - ln i for the best mu = lambda / 2, zero for the
// rest, summing to one.
Eigen::VectorXd cmaes_rank_weights(int lambda);

}  // namespace isoemp
