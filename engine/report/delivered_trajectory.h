#pragma once

#include <string>

#include <Eigen/Core>

#include "optim/problem.h"
#include "optim/snapshot.h"
#include "timing/retiming.h"

namespace isoemp {

// What a run hands back: the search's result (a path on the demonstration's clock) timed by
// problem.timing, with the search's other per-sample values carried to the delivered samples
// by their path time.
struct DeliveredTrajectory {
  Retiming timing;
  // Why no timing keeps the limits ("" when one does). The path's own clock is then
  // delivered, and the verdict says what it exceeds.
  std::string infeasible;
  Eigen::MatrixXd X_H;  // per delivered sample: the demonstration in D
  Eigen::MatrixXd X_W;  // the adapted trajectory in W
  Eigen::VectorXd e;    // the IK residual
  int samples() const { return static_cast<int>(timing.q.rows()); }
};

// The search's result timed by problem.timing within problem.cost's limits.
DeliveredTrajectory deliver(const Problem& problem, const Snapshot& result);

// "timing follow: 3.41 s for the demonstrated 3 s (1.14x), 12 samples at 120 Hz".
std::string timing_line(const DeliveredTrajectory& delivered);

// Rows of `samples` (taken at k * dt) at the path times s, linearly between neighbours.
Eigen::MatrixXd at_path_times(const Eigen::MatrixXd& samples, double dt, const Eigen::VectorXd& s);

}  // namespace isoemp
