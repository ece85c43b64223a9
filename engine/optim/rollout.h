#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cost/cost_breakdown.h"
#include "ik/ik_solver.h"
#include "ik/trajectory_ik.h"
#include "optim/problem.h"
#include "optim/snapshot.h"

namespace isoemp {

// What one roll-out of theta produced.
struct Rollout {
  PolicyParameters theta;
  Eigen::Isometry3d T_WD = Eigen::Isometry3d::Identity();
  Eigen::MatrixXd X_D;  // T x 3
  Eigen::MatrixXd X_W;  // T x 3
  TrajectoryIkResult ik;
  CostBreakdown cost;
};

// Scratch for roll-outs, one per thread.
class RolloutWorkspace {
 public:
  explicit RolloutWorkspace(const Problem& problem);
  std::unique_ptr<IkSolver> tracker;     // warm-started steps
  std::unique_ptr<IkSolver> first_step;  // step 1 from q0, with restarts
  IkResult step;
  std::vector<Eigen::Isometry3d> targets;
  Rollout rollout;  // a noisy roll-out's result, reused: after the first nothing allocates
};

// theta_S conditioned on the via-points (Problem::via_projection, kept in out.theta), then
// X_D = Phi theta_S, X_W = T_WD(theta_L) X_D, IK tracking from q0, then the cost. A pure
// function of (problem, theta, seed): `seed` drives the first step's random restarts. With
// a workspace and an `out` that have run once, allocation-free.
void run_rollout(const Problem& problem, const PolicyParameters& theta, std::uint64_t seed,
                 RolloutWorkspace& workspace, Rollout& out);

// The roll-out's results as a Snapshot (update, converged and seconds left for the caller).
Snapshot to_snapshot(Rollout&& rollout);

// A well-mixed seed for (base, update, roll-out index) (SplitMix64).
std::uint64_t derive_seed(std::uint64_t base, std::uint64_t update, std::uint64_t index);

}  // namespace isoemp
