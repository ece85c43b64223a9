#pragma once

#include <chrono>
#include <memory>
#include <vector>

#include "optim/policy_updater.h"
#include "optim/problem.h"
#include "optim/snapshot.h"

namespace isoemp {

class WorkerPool;
class RolloutWorkspace;
class ExplorationNoise;

// The ISOEMP loop (paper Algorithm 2). Per update: a clean roll-out of theta (published as a
// Snapshot; success ends the search when its total cost < min_total_cost), `rollouts` noisy
// roll-outs theta + eps in parallel, and the updater's weighted mean of the samples as the
// new theta. Noise for roll-out i of update k comes from derive_seed(seed, k, i), so the
// result is bit-identical for any thread count.
class IsoempOptimizer {
 public:
  // threads <= 0: one per core.
  IsoempOptimizer(std::shared_ptr<const Problem> problem, int threads = 0);
  ~IsoempOptimizer();

  void add_observer(OptimizationObserver* observer);

  // One update: evaluates and publishes the clean roll-out of the current theta, then (unless
  // done) explores and updates. Returns false once the search is over (success, or the
  // clean roll-out after the last update has been published).
  bool step();
  // Steps until done; returns the last snapshot.
  std::shared_ptr<const Snapshot> run();

  const Problem& problem() const { return *problem_; }
  int threads() const;
  bool done() const { return done_; }
  const std::vector<std::shared_ptr<const Snapshot>>& history() const { return history_; }

 private:
  std::shared_ptr<const Problem> problem_;
  std::unique_ptr<WorkerPool> pool_;
  std::vector<std::unique_ptr<RolloutWorkspace>> workspaces_;
  std::unique_ptr<ExplorationNoise> noise_;
  std::unique_ptr<PolicyUpdater> updater_;
  std::vector<OptimizationObserver*> observers_;
  std::vector<std::shared_ptr<const Snapshot>> history_;
  PolicyParameters theta_;
  int update_ = 0;
  bool done_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace isoemp
