#pragma once

#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cost/cost_breakdown.h"
#include "policy/policy_parameters.h"

namespace isoemp {

// The clean roll-out of one update, immutable once published: observers (CLI progress,
// editor view, report writer) may keep it as long as they like.
struct Snapshot {
  int update = 0;  // 0: the initial guess; k: after k updates
  PolicyParameters theta;
  Eigen::Isometry3d T_WD = Eigen::Isometry3d::Identity();
  Eigen::MatrixXd X_D;  // T x 3
  Eigen::MatrixXd X_W;  // T x 3
  Eigen::MatrixXd q;    // T x dof
  Eigen::VectorXd e;    // T
  CostBreakdown cost;
  bool success = false;  // cost.total < min_total_cost
  // The search ends here before its update budget: success, or its best clean cost has
  // stopped improving (optimizer.tolerance over optimizer.patience updates).
  bool converged = false;
  double seconds = 0.0;  // wall time since the search started
};

// The snapshot with X_D, X_W, q and e empty: what an optimizer's history keeps of an update
// that is neither its first, its best nor its latest (IsoempOptimizer::history()).
inline Snapshot without_paths(const Snapshot& s) {
  Snapshot thin;
  thin.update = s.update;
  thin.theta = s.theta;
  thin.T_WD = s.T_WD;
  thin.cost = s.cost;
  thin.success = s.success;
  thin.converged = s.converged;
  thin.seconds = s.seconds;
  return thin;
}

// Told of every snapshot the search publishes (CLI progress, the editor's view, writers).
class OptimizationObserver {
 public:
  virtual ~OptimizationObserver() = default;
  virtual void on_snapshot(const std::shared_ptr<const Snapshot>& snapshot) = 0;
};

}  // namespace isoemp
