#pragma once

#include <cstdint>

namespace isoemp {

// Position only is the paper's X_t = [x, y, z]; pose adds orientation.
enum class IkMode { kPosition, kPose };

enum class IkMethod {
  kLevenbergMarquardt,  // ours: damped least squares with adaptive damping (default)
  kPaperAlgorithm1,     // Maeda et al. 2016, Algorithm 1: pseudo-inverse steps, keep the best
  kKdlNrJl,             // orocos-kdl ChainIkSolverPos_NR_JL (peer, pose mode only)
  kKdlLma,              // orocos-kdl ChainIkSolverPos_LMA (peer)
};

// How an IK solve runs: position or pose mode, tolerance, iteration cap, restarts.
struct IkOptions {
  IkMode mode = IkMode::kPosition;
  // Converged when ||e|| < tolerance, e = [position error (m); orientation_weight * rotation
  // error (rad)] in pose mode, the position error alone in position mode.
  double tolerance = 1e-6;
  int max_iterations = 100;
  double orientation_weight = 1.0;  // metres per radian
  // Random restarts (uniform within the joint limits) after a failed attempt; 0 = none.
  int restarts = 0;
  std::uint64_t seed = 1;
  // Algorithm 1 only: the learning rate that scales each pseudo-inverse step.
  double alpha = 0.5;
};

}  // namespace isoemp
