#include "optim/isoemp_optimizer.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "optim/exploration_noise.h"
#include "optim/rollout.h"
#include "optim/search_distribution.h"
#include "optim/worker_pool.h"
#include "policy/location_transform.h"

namespace isoemp {

IsoempOptimizer::IsoempOptimizer(std::shared_ptr<const Problem> problem, int threads)
    : pool_(std::make_unique<WorkerPool>(threads)) {
  theta_ = problem->theta0;
  adopt(std::move(problem));
  start_ = std::chrono::steady_clock::now();
}

void IsoempOptimizer::adopt(std::shared_ptr<const Problem> problem) {
  problem_ = std::move(problem);
  // Each worker frees and makes its own: see WorkerPool::on_each_worker.
  workspaces_.resize(pool_->size());
  pool_->on_each_worker([&](int worker) {
    workspaces_[worker].reset();
    workspaces_[worker] = std::make_unique<RolloutWorkspace>(*problem_);
  });
  noise_ = std::make_unique<ExplorationNoise>(problem_->basis.N(), problem_->exploration);
  const OptimizerSettings& o = problem_->optimizer;
  if (o.method == UpdaterMethod::kPi2) {
    updater_ = std::make_unique<Pi2Updater>(o.h);
  } else if (o.method == UpdaterMethod::kCmaes) {
    updater_ = std::make_unique<CmaesUpdater>();
  } else {
    updater_ = std::make_unique<RepsUpdater>(o.epsilon);
  }
  // A new distribution starts at the scene's sigmas; a swapped-in problem whose exploration
  // keeps its structure keeps the step size the search has reached.
  const int D = static_cast<int>(problem_->theta0.theta_S.cols());
  const std::vector<int> active = noise_->active_dimensions(D);
  if (!distribution_ || !distribution_->same_structure(noise_->dimension(D), active, o)) {
    distribution_ = std::make_unique<SearchDistribution>(noise_->dimension(D), active, o);
  } else {
    distribution_->set_settings(o);
  }
}

std::shared_ptr<const Snapshot> IsoempOptimizer::result() const {
  if (problem_->optimizer.deliver == Delivery::kLast || !best_) {
    return history_.empty() ? nullptr : history_.back();
  }
  return best_;
}

double IsoempOptimizer::exploration_scale() const { return distribution_->scale(); }

void IsoempOptimizer::set_problem(std::shared_ptr<const Problem> problem) {
  if (problem->model->dof() != problem_->model->dof() ||
      problem->X_H.rows() != problem_->X_H.rows() || problem->basis.N() != problem_->basis.N()) {
    throw Error("the new problem has another robot, length or basis count: restart the search");
  }
  adopt(std::move(problem));
  done_ = false;
  evaluated_ = false;
  // Costs under the old problem do not compare with the new: the best starts anew.
  epoch_update_ = update_;
  best_so_far_.clear();
  best_.reset();
}

IsoempOptimizer::~IsoempOptimizer() {
  pool_->on_each_worker([&](int worker) { workspaces_[worker].reset(); });  // as in adopt()
}

int IsoempOptimizer::threads() const { return pool_->size(); }

void IsoempOptimizer::add_observer(OptimizationObserver* observer) {
  observers_.push_back(observer);
}

void IsoempOptimizer::run_clean(int update, const PolicyParameters& theta,
                                RolloutWorkspace& workspace, Rollout& out) {
  // Its restarts use index 0 of a stream no noisy roll-out shares.
  const Problem& p = *problem_;
  run_rollout(p, theta, derive_seed(p.optimizer.seed, update, ~0ull), workspace, out);
}

std::shared_ptr<const Snapshot> IsoempOptimizer::evaluate() {
  if (clean_rollouts_.empty()) clean_rollouts_.resize(1);
  run_clean(update_, theta_, *workspaces_[0], clean_rollouts_[0]);  // on this thread: worker 0
  return publish(std::move(clean_rollouts_[0]));
}

std::shared_ptr<const Snapshot> IsoempOptimizer::publish(Rollout&& clean) {
  const Problem& p = *problem_;
  auto snapshot = std::make_shared<Snapshot>(to_snapshot(std::move(clean)));
  snapshot->update = update_;
  snapshot->success = snapshot->cost.total < p.optimizer.min_total_cost;
  snapshot->seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (!history_.empty() && history_.back()->update == update_) history_.pop_back();  // re-priced

  // The best so far, and whether it has stopped improving.
  const size_t index = static_cast<size_t>(update_ - epoch_update_);
  best_so_far_.resize(std::min(best_so_far_.size(), index));
  const bool better =
      best_so_far_.empty() || snapshot->cost.total < history_[best_so_far_.back()]->cost.total;
  history_.push_back(snapshot);
  best_so_far_.push_back(better ? history_.size() - 1 : best_so_far_.back());
  best_ = history_[best_so_far_.back()];
  bool stalled = false;
  const int patience = p.optimizer.patience;
  if (p.optimizer.tolerance > 0.0 && update_ - patience >= std::max(epoch_update_, window_start_)) {
    const double before = history_[best_so_far_[index - patience]]->cost.total;
    stalled = before - best_->cost.total <= p.optimizer.tolerance * std::abs(before);
  }
  snapshot->converged = snapshot->success || stalled;
  done_ = snapshot->converged || update_ >= p.optimizer.updates + extra_updates_;
  thin_history();
  for (OptimizationObserver* o : observers_) o->on_snapshot(snapshot);
  evaluated_ = true;
  return snapshot;
}

// What nothing reads loses its paths: a search's memory stays that of a few roll-outs
// however long it runs, and the next clean roll-out reuses the storage freed here. Kept, every
// update's paths took new memory (12 MB for golf_lwr4, 3000 first-touch page faults of about
// 10 us each on these machines, on the thread the others wait for): one thread 0.87 -> 0.83 s.
void IsoempOptimizer::thin_history() {
  // Re-pricing the latest (evaluate() again) cannot hand the title back to an earlier best:
  // within a problem the same update prices the same, and set_problem() starts the best anew.
  const std::array<size_t, 3> keep = {0, best_so_far_.back(), history_.size() - 1};
  for (size_t i : with_paths_) {
    if (i < history_.size() && std::find(keep.begin(), keep.end(), i) == keep.end()) {
      history_[i] = std::make_shared<const Snapshot>(without_paths(*history_[i]));
    }
  }
  with_paths_ = keep;
}

bool IsoempOptimizer::step() { return advance(false); }

bool IsoempOptimizer::advance(bool may_hold_back) {
  if (done_) return false;
  const Problem& p = *problem_;
  // This update's clean roll-out, unless evaluate() has just published it. After the last
  // update it (and any held back) is all there is to do.
  const bool clean_due = !evaluated_;
  evaluated_ = false;
  const bool explore = !(clean_due && update_ >= p.optimizer.updates + extra_updates_);
  const std::uint64_t base = p.optimizer.seed;

  // The noisy roll-outs, the held-back clean ones and this update's (from index K on) in
  // parallel: each writes only its own slot. A clean roll-out does not depend on the noisy
  // ones, and they are only used once it has been published and found the search not yet
  // converged.
  const int K = explore ? p.optimizer.rollouts : 0;
  // 30 noisy roll-outs and a clean one keep one of 2 threads busy for 16 while the other
  // waits after 15. So when the noisy ones fill every thread evenly, clean roll-outs are held
  // back until there is one for each thread, to run beside a later update's noisy ones: on 2
  // threads every other update runs 32 jobs and the others 30 (golf_lwr4: 1 % faster; the
  // roll-outs' uneven lengths still leave a thread waiting at the end of most updates).
  const int n = pool_->size();
  const int spare = (n - K % n) % n;  // threads the noisy ones leave a round short
  const int earlier = held_count_;
  const bool hold = may_hold_back && explore && clean_due && earlier + 1 > spare && earlier + 1 < n;
  if (hold) {
    // Into the storage of an earlier one where there is one: the same sizes, no allocation.
    if (held_count_ == static_cast<int>(held_.size())) {
      held_.push_back({update_, theta_, *distribution_});
    } else {
      HeldClean& h = held_[held_count_];  // member by member: Eigen keeps the storage
      h.update = update_;
      h.theta = theta_;
      h.distribution = *distribution_;
    }
    ++held_count_;
  }
  const int cleans = hold ? 0 : earlier + (clean_due ? 1 : 0);
  const int held = hold ? 0 : earlier;  // the held-back ones that run now, first
  // Reused: publishing moves their paths out but leaves arm mode's joint frames (320 kB for
  // golf_lwr4_arm), which a fresh Rollout allocated and paged in again at every update.
  if (static_cast<int>(clean_rollouts_.size()) < cleans) clean_rollouts_.resize(cleans);
  // Fresh at every update, each allocated by the thread that draws it (see
  // WorkerPool::on_each_worker): reused, they were written by one thread in another's arena.
  std::vector<PolicyParameters> noise(K);
  std::vector<Eigen::VectorXd> z(K), y(K);  // each step's normals and whitened step
  Eigen::VectorXd costs(K);
  pool_->parallel_for(K + cleans, [&](int i, int worker) {
    if (i >= K) {
      const int c = i - K;
      if (c < held) {
        run_clean(held_[c].update, held_[c].theta, *workspaces_[worker], clean_rollouts_[c]);
      } else {
        run_clean(update_, theta_, *workspaces_[worker], clean_rollouts_[c]);
      }
      return;
    }
    std::mt19937_64 rng(derive_seed(base, update_, i));
    PolicyParameters& eps = noise[i];
    eps.theta_S.resize(theta_.theta_S.rows(), theta_.theta_S.cols());
    distribution_->sample(rng, z[i], y[i]);
    noise_->map(y[i], eps.theta_L, eps.theta_S);
    const PolicyParameters sample{theta_.theta_L + eps.theta_L, theta_.theta_S + eps.theta_S};
    Rollout& r = workspaces_[worker]->rollout;
    run_rollout(p, sample, rng(), *workspaces_[worker], r);
    costs[i] = r.cost.total;
  });
  // Published in update order. One that ends the search puts the search back where it was at
  // that update, as if the later updates had never been explored.
  const int now = update_;
  for (int c = 0; c < held; ++c) {
    update_ = held_[c].update;
    publish(std::move(clean_rollouts_[c]));
    if (done_) {
      theta_ = held_[c].theta;
      *distribution_ = held_[c].distribution;
      held_count_ = 0;
      evaluated_ = false;
      return false;
    }
  }
  update_ = now;
  held_count_ -= held;  // all of them, or none
  if (cleans > held) {
    publish(std::move(clean_rollouts_[held]));
    evaluated_ = false;
  }
  if (done_ || !explore) return false;

  // The weighted mean of the samples, as theta plus the weighted mean of their noise (exact
  // where the noise is zero: locked components, a frozen shape), summed in a fixed order so
  // that it is the same for any thread count.
  const Eigen::VectorXd w = updater_->weights(costs);
  for (int i = 0; i < K; ++i) {
    theta_.theta_L += w[i] * noise[i].theta_L;
    theta_.theta_S += w[i] * noise[i].theta_S;
  }
  // Back onto the via-points (a no-op without them): the mean stays the shape its clean
  // roll-out runs, and does not wander along directions the projection takes out anyway.
  p.via_projection.apply(location_to_transform(theta_.theta_L), theta_.theta_S);
  distribution_->update(z, y, w);
  ++update_;
  return true;
}

void IsoempOptimizer::resume(int more) {
  if (!done_ || history_.empty() || history_.back()->success) return;
  extra_updates_ = update_ + more - problem_->optimizer.updates;
  window_start_ = update_;
  done_ = false;
}

std::shared_ptr<const Snapshot> IsoempOptimizer::run() {
  while (advance(true)) {
  }
  return history_.back();
}

}  // namespace isoemp
