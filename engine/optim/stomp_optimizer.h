#pragma once

#include <chrono>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "optim/policy_updater.h"
#include "optim/problem.h"
#include "optim/snapshot.h"

namespace isoemp {

class WorkerPool;

// The STOMP baseline's settings: its joint noise, its IK-like weight and how it updates.
struct StompSettings {
  // Std-dev of the smooth joint noise at its peak [rad; m for prismatic joints].
  double sigma = 0.03;
  // Weight of an IK term's analogue, sum_t ||FK_t - T_WD0 X_H,t||. 0 (the paper's): STOMP's
  // cost is the scene's C_MP on the FK path, so the distance to the demonstration placed in W
  // costs only its dissimilarity v1. < 0: also the problem's w, as ISOEMP weighs its IK
  // residual (then STOMP pays w + v1 for what ISOEMP pays w for).
  double tracking_weight = 0.0;
  // STOMP's own update (Kalakrishnan et al. 2011): every time step weighs the samples by the
  // cost at that step, so a local problem (a collision) gets a local answer. false: one
  // weight per sample from its total cost, as ISOEMP updates theta; from the IK start, which
  // already minimizes the tracking distance step by step, that mean of smooth whole-motion
  // noise drifts away and the cost rises.
  bool per_step = true;
  // Also STOMP's projection of the per-step update through M (Sigma, each column scaled to a
  // maximum of 1/T). Off: the clipped Sigma spans the whole motion, so M spreads a local
  // update over all of it and shrinks it by its share of T (the letter's collision stays);
  // the samples are smooth already, and so is their per-step mean.
  bool smooth_update = false;
  // The demonstration floats (the paper's "the trajectory is allowed to float in the
  // workspace"): every path is measured against D rigidly placed onto it (rigid_fit_distances
  // over the location's unlocked components: the placement of least summed distance, what
  // the terms charge), not against D pinned at theta_L0, so that STOMP searches the location
  // through its joint noise and moving the whole letter costs nothing. With the per-step
  // update, the samples' step costs are all measured against the current path's fit (each
  // against its own fit, the update combined steps that were measured against different
  // letters: on letter-a the cost rose from 363 to 2475 in 60 updates); one weight per sample
  // takes each sample's own fit.
  bool floating = false;
};

// The baseline of the paper's Fig. 5: STOMP on the joint trajectory q_1:T itself. Each joint
// gets the clipped smooth noise of ExplorationNoise::smooth_covariance(T, true) (start and goal
// float), samples are saturated at the joint limits, and a sample's cost is the problem's
// CostModel evaluated on the FK path, with X_D = T_WD0^-1 FK (so the dissimilarity is v1 times
// the distance between the FK path and the demonstration placed in W at theta_L0), collision
// and via-points on the FK path, plus tracking_weight times that same distance in place of
// C_IK (CostBreakdown::ik). The start q_1:T is the IK tracking of the initial placement
// (ISOEMP's first clean roll-out). With `floating`, T_WD0 above is each path's own best rigid
// placement of D instead. Same updater (per time step or per sample), roll-out and
// update counts, and per-(seed, update, roll-out) seeds as IsoempOptimizer; Snapshots carry
// X_W = FK path, X_D = T_WD^-1 FK path, T_WD and theta_L the placement it was measured against,
// and as e_t that distance (pictures colour by it).
class StompOptimizer {
 public:
  StompOptimizer(std::shared_ptr<const Problem> problem, const StompSettings& settings = {},
                 int threads = 0);
  ~StompOptimizer();

  void add_observer(OptimizationObserver* observer);
  bool step();
  std::shared_ptr<const Snapshot> run();

  const Problem& problem() const { return *problem_; }
  const StompSettings& settings() const { return settings_; }
  bool done() const { return done_; }
  const std::vector<std::shared_ptr<const Snapshot>>& history() const { return history_; }
  const Eigen::MatrixXd& q() const { return q_; }

  // The cost of q_1:T term by term, and step by step (`local`, T): the steps' costs sum to
  // the total; a via-point counts at its step, a joint acceleration at its middle step.
  CostBreakdown evaluate(const Eigen::MatrixXd& q, Eigen::VectorXd* local = nullptr) const;

 private:
  struct Evaluation;
  // `placement`: D placed there instead of T_WD0 or the path's own fit.
  void evaluate(const Eigen::MatrixXd& q, Evaluation& out,
                const Eigen::Isometry3d* placement = nullptr) const;

  std::shared_ptr<const Problem> problem_;
  StompSettings settings_;
  std::unique_ptr<WorkerPool> pool_;
  std::unique_ptr<PolicyUpdater> updater_;
  double tracking_weight_ = 0.0;
  std::unique_ptr<CostModel> step_cost_;               // dissimilarity and collision
  std::unique_ptr<CostModel> acceleration_cost_;       // joint acceleration only
  std::vector<std::unique_ptr<CostModel>> via_costs_;  // one via-point each
  std::vector<int> via_steps_;
  Eigen::MatrixXd factor_;     // lower Cholesky factor of sigma^2 Sigma (T x T)
  Eigen::MatrixXd smoothing_;  // STOMP's M: Sigma, each column scaled to a maximum of 1/T
  Eigen::MatrixXd X_H_W;       // the demonstration placed in W at theta_L0
  Eigen::Isometry3d T_WD0_;
  std::vector<OptimizationObserver*> observers_;
  std::vector<std::shared_ptr<const Snapshot>> history_;
  Eigen::MatrixXd q_;  // T x dof
  int update_ = 0;
  bool done_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace isoemp
