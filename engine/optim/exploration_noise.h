#pragma once

#include <array>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "policy/location_transform.h"

namespace isoemp {

// Extra noise on the shape weights around one moment of the motion, independent per weight
// and on top of the smooth noise. The smooth noise moves neighbouring weights together, so
// it hardly changes the local speed; a temporal via-point (a speed at the ball) needs the
// weights around it to move apart, stretching or compressing the path there.
struct LocalShapeNoise {
  double at = 0.0;     // where, as a fraction of the motion: 0 the start, 1 the end
  double sigma = 0.0;  // std-dev of the weight centred there [m]
  double width = 1.0;  // std-dev of its Gaussian window over the weights [centre spacings]
};

// The exploration of a search: theta_L's std-devs [m, rad] and locks, the shape's sigma_S [m].
struct ExplorationSettings {
  LocationParameters sigma_L = LocationParameters::Zero();  // std-dev per theta_L component
  std::array<bool, 6> locked{};                             // locked components never move
  double sigma_S = 0.0;  // std-dev of the most variable shape weight [m]; 0 freezes the shape
  bool clipped = true;   // paper Fig. 3: the ends keep their variance
  std::vector<LocalShapeNoise> local;  // none by default: eq. 8 alone
};

// STOMP-style smooth exploration (paper eq. 8). Shape noise eps_S (N x D) has, in every
// Cartesian dimension independently, the covariance sigma_S^2 * Sigma with
//   Sigma = (A^T A)^-1 / max(A^T A)^-1,
// A the M x M second-difference matrix [1 -2 1] with zero boundary values. Unclipped, M = N:
// the variance vanishes towards both ends, pinning start and goal. Clipped (the default),
// the matrix is built on M = N + 2P points with P = N padding points on each side and the
// central N x N block kept: the ends keep about 90 % of the peak standard deviation, so the
// whole trajectory may float. Each LocalShapeNoise adds the diagonal
// (sigma exp(-(n - at (N - 1))^2 / (2 width^2)))^2 for weight n. Location noise is diagonal,
// sigma_L^2.
class ExplorationNoise {
 public:
  ExplorationNoise(int N, const ExplorationSettings& settings);

  // Unit-maximum smooth covariance (N x N) as above.
  static Eigen::MatrixXd smooth_covariance(int N, bool clipped);

  const ExplorationSettings& settings() const { return settings_; }
  // sigma_S^2 Sigma plus the local diagonals (zero when sigma_S is 0: the shape is frozen).
  const Eigen::MatrixXd& shape_covariance() const { return shape_covariance_; }

  // Draws eps_L (zero for locked components) and eps_S (N x eps_S.cols()).
  void sample(std::mt19937_64& rng, LocationParameters& eps_L, Eigen::MatrixXd& eps_S) const;

  // Whitened coordinates: a vector y of 6 + N D standard units (theta_L's six, then the shape
  // weights column by column) maps to eps_L = sigma_L y (zero where locked) and, per
  // Cartesian column, eps_S = L y with L the factor of shape_covariance(). sample() is
  // map(draw_standard()).
  int dimension(int D) const { return 6 + N_ * D; }
  void draw_standard(std::mt19937_64& rng, Eigen::VectorXd& z) const;  // z sized dimension(D)
  void map(const Eigen::VectorXd& y, LocationParameters& eps_L, Eigen::MatrixXd& eps_S) const;
  // The whitened coordinates that move anything: unlocked location components with a
  // std-dev, and the shape weights unless the shape is frozen.
  std::vector<int> active_dimensions(int D) const;

 private:
  int N_;
  ExplorationSettings settings_;
  Eigen::MatrixXd shape_covariance_;
  Eigen::MatrixXd shape_factor_;  // lower Cholesky factor of shape_covariance_
};

}  // namespace isoemp
