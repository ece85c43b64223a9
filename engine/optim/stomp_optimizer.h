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

struct StompSettings {
  // Std-dev of the smooth joint noise at its peak [rad; m for prismatic joints].
  double sigma = 0.03;
  // Weight of the distance between the FK path and the demonstration placed in W, which takes
  // the dissimilarity term's place; < 0: the problem's v1.
  double distance_weight = -1.0;
};

// The baseline of the paper's Fig. 5: STOMP on the joint trajectory q_1:T itself. Each joint
// gets the clipped smooth noise of ExplorationNoise::smooth_covariance(T, true) (start and goal
// float), samples are saturated at the joint limits, and a sample's cost is the problem's
// CostModel evaluated on the FK path: the dissimilarity term becomes the distance between
// the FK path and the demonstration placed in W at theta_L0 (distance_weight sum_t ||FK_t -
// T_WD0 X_H,t||), collision and via-points act on the FK path, and C_IK is zero (there is no
// IK). The start
// q_1:T is the IK tracking of the initial placement (ISOEMP's first clean roll-out). Same
// updaters, roll-out and update counts, and per-(seed, update, roll-out) seeds as
// IsoempOptimizer; Snapshots carry X_W = FK path, X_D = T_WD0^-1 FK path and as e_t that
// distance ||FK_t - T_WD0 X_H,t|| (so pictures colour the path by it).
class StompOptimizer {
 public:
  StompOptimizer(std::shared_ptr<const Problem> problem, const StompSettings& settings = {},
                 int threads = 0);
  ~StompOptimizer();

  void add_observer(OptimizationObserver* observer);
  bool step();
  std::shared_ptr<const Snapshot> run();

  const Problem& problem() const { return *problem_; }
  bool done() const { return done_; }
  const std::vector<std::shared_ptr<const Snapshot>>& history() const { return history_; }
  const Eigen::MatrixXd& q() const { return q_; }

 private:
  struct Evaluation;
  void evaluate(const Eigen::MatrixXd& q, Evaluation& out) const;

  std::shared_ptr<const Problem> problem_;
  StompSettings settings_;
  std::unique_ptr<WorkerPool> pool_;
  std::unique_ptr<PolicyUpdater> updater_;
  std::unique_ptr<CostModel> cost_;  // the problem's, v1 replaced by the distance weight
  Eigen::MatrixXd factor_;           // lower Cholesky factor of sigma^2 Sigma (T x T)
  Eigen::MatrixXd X_H_W;             // the demonstration placed in W at theta_L0
  Eigen::Isometry3d T_WD0_;
  std::vector<OptimizationObserver*> observers_;
  std::vector<std::shared_ptr<const Snapshot>> history_;
  Eigen::MatrixXd q_;  // T x dof
  int update_ = 0;
  bool done_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace isoemp
