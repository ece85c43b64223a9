#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <vector>

#include "optim/policy_updater.h"
#include "optim/problem.h"
#include "optim/rollout.h"
#include "optim/search_distribution.h"
#include "optim/snapshot.h"

namespace isoemp {

class WorkerPool;
class RolloutWorkspace;
class ExplorationNoise;

// The ISOEMP loop (paper Algorithm 2). Per update: a clean roll-out of theta (published as a
// Snapshot; success ends the search when its total cost < min_total_cost), `rollouts` noisy
// roll-outs theta + eps, all of them in parallel, the updater's weighted mean of the samples as the
// new theta, and the exploration's own update (decay, adapted covariance or CMA-ES). Noise for
// roll-out i of update k comes from derive_seed(seed, k, i), so the result is bit-identical
// for any thread count. The search hands back result(): its best clean roll-out (or, with
// Delivery::kLast, the last one), and ends early once the best stops improving
// (optimizer.tolerance over optimizer.patience updates).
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
  // Publishes the clean roll-out of the current theta without exploring: after step(), to show
  // the update's result at once (step() then does not repeat it), or after set_problem, to show
  // what the new cost makes of it. It replaces a published snapshot of the same update.
  std::shared_ptr<const Snapshot> evaluate();
  // Steps until done; returns the last snapshot. The same snapshots and result as step()
  // until done, but a clean roll-out may run beside a later update's noisy ones (see
  // advance), so observers may see a snapshot an update late.
  std::shared_ptr<const Snapshot> run();
  // After the search is done (budget or convergence, not success): allows `more` updates
  // from the current theta and exploration, with a fresh convergence window.
  void resume(int more);

  // Swaps in a problem of the same structure (robot, T, N): weights, noise, obstacles,
  // via-points, the updater or the update count take effect at the next step; theta and the
  // update count stay, and the next step re-publishes the current update under the new cost.
  // Throws Error when the structure differs.
  void set_problem(std::shared_ptr<const Problem> problem);

  const Problem& problem() const { return *problem_; }
  const PolicyParameters& theta() const { return theta_; }
  int update() const { return update_; }
  int threads() const;
  bool done() const { return done_; }
  // Every published update's snapshot, in order. Only the first, the best and the latest keep
  // their paths; the others keep their parameters and costs, with X_D, X_W, q and e empty (see
  // without_paths). Observers get every snapshot whole.
  const std::vector<std::shared_ptr<const Snapshot>>& history() const { return history_; }
  // What the search delivers: the best clean roll-out under the current problem (the first of
  // equals), or the latest with Delivery::kLast.
  std::shared_ptr<const Snapshot> result() const;
  // The best clean roll-out under the current problem.
  const std::shared_ptr<const Snapshot>& best() const { return best_; }
  // The exploration's step size relative to the scene's sigmas (1 at the start).
  double exploration_scale() const;

 private:
  // A clean roll-out held back to run beside a later update's noisy ones, with the state to
  // return to should it end the search.
  struct HeldClean {
    int update;
    PolicyParameters theta;
    SearchDistribution distribution;
  };

  void adopt(std::shared_ptr<const Problem> problem);
  // step(); with may_hold_back, this update's clean roll-out may wait for a later update's
  // parallel run when that evens out the threads' work.
  bool advance(bool may_hold_back);
  // The clean roll-out of theta at `update`, into out (advance() runs it beside the noisy
  // ones, in the workspace of the worker that takes it); publish() turns it into that
  // update's snapshot.
  void run_clean(int update, const PolicyParameters& theta, RolloutWorkspace& workspace,
                 Rollout& out);
  std::shared_ptr<const Snapshot> publish(Rollout&& clean);
  // Drops the paths of the snapshots that publish() has just made neither the first, the best
  // nor the latest (see history()).
  void thin_history();

  std::shared_ptr<const Problem> problem_;
  std::unique_ptr<WorkerPool> pool_;
  std::vector<std::unique_ptr<RolloutWorkspace>> workspaces_;  // one per worker
  std::vector<Rollout> clean_rollouts_;  // one per clean roll-out of a parallel run
  std::vector<HeldClean> held_;          // the first held_count_, in update order
  int held_count_ = 0;                   // 0 whenever run() returns
  std::unique_ptr<ExplorationNoise> noise_;
  std::unique_ptr<SearchDistribution> distribution_;
  std::unique_ptr<PolicyUpdater> updater_;
  std::vector<OptimizationObserver*> observers_;
  std::vector<std::shared_ptr<const Snapshot>> history_;
  std::shared_ptr<const Snapshot> best_;
  // The best clean roll-out up to each update since the problem was last swapped in, as its
  // index in history_.
  std::vector<size_t> best_so_far_;
  // The indices in history_ whose snapshots keep their paths: the first, the best, the latest.
  std::array<size_t, 3> with_paths_ = {0, 0, 0};
  int epoch_update_ = 0;   // the update at which the current problem was swapped in
  int extra_updates_ = 0;  // resume(): the budget is optimizer.updates + this
  int window_start_ = 0;   // the first update the convergence test may look back to
  PolicyParameters theta_;
  int update_ = 0;
  bool done_ = false;
  bool evaluated_ = false;  // the latest snapshot is this update's, under this problem
  std::chrono::steady_clock::time_point start_;
};

}  // namespace isoemp
