#include "optim/isoemp_optimizer.h"

#include "common/error.h"
#include "optim/exploration_noise.h"
#include "optim/rollout.h"
#include "optim/worker_pool.h"

namespace isoemp {

IsoempOptimizer::IsoempOptimizer(std::shared_ptr<const Problem> problem, int threads)
    : pool_(std::make_unique<WorkerPool>(threads)) {
  theta_ = problem->theta0;
  adopt(std::move(problem));
  start_ = std::chrono::steady_clock::now();
}

void IsoempOptimizer::adopt(std::shared_ptr<const Problem> problem) {
  problem_ = std::move(problem);
  workspaces_.clear();
  for (int i = 0; i < pool_->size(); ++i) {
    workspaces_.push_back(std::make_unique<RolloutWorkspace>(*problem_));
  }
  noise_ = std::make_unique<ExplorationNoise>(problem_->basis.N(), problem_->exploration);
  const OptimizerSettings& o = problem_->optimizer;
  if (o.method == UpdaterMethod::kPi2) {
    updater_ = std::make_unique<Pi2Updater>(o.h);
  } else {
    updater_ = std::make_unique<RepsUpdater>(o.epsilon);
  }
}

void IsoempOptimizer::set_problem(std::shared_ptr<const Problem> problem) {
  if (problem->model->dof() != problem_->model->dof() ||
      problem->X_H.rows() != problem_->X_H.rows() || problem->basis.N() != problem_->basis.N()) {
    throw Error("the new problem has another robot, length or basis count: restart the search");
  }
  adopt(std::move(problem));
  done_ = false;
  evaluated_ = false;
}

IsoempOptimizer::~IsoempOptimizer() = default;

int IsoempOptimizer::threads() const { return pool_->size(); }

void IsoempOptimizer::add_observer(OptimizationObserver* observer) {
  observers_.push_back(observer);
}

std::shared_ptr<const Snapshot> IsoempOptimizer::evaluate() {
  const Problem& p = *problem_;
  // The clean roll-out; its restarts use index 0 of a stream no noisy roll-out shares.
  Rollout clean;
  run_rollout(p, theta_, derive_seed(p.optimizer.seed, update_, ~0ull), *workspaces_[0], clean);
  auto snapshot = std::make_shared<Snapshot>(to_snapshot(std::move(clean)));
  snapshot->update = update_;
  snapshot->converged = snapshot->cost.total < p.optimizer.min_total_cost;
  snapshot->seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  done_ = snapshot->converged || update_ >= p.optimizer.updates;
  if (!history_.empty() && history_.back()->update == update_) history_.pop_back();  // re-priced
  history_.push_back(snapshot);
  for (OptimizationObserver* o : observers_) o->on_snapshot(snapshot);
  evaluated_ = true;
  return snapshot;
}

bool IsoempOptimizer::step() {
  if (done_) return false;
  if (!evaluated_) evaluate();  // unless evaluate() has just published this update
  evaluated_ = false;
  if (done_) return false;
  const Problem& p = *problem_;
  const std::uint64_t base = p.optimizer.seed;

  // Noisy roll-outs in parallel: each writes only its own slot.
  const int K = p.optimizer.rollouts;
  std::vector<PolicyParameters> noise(K);
  Eigen::VectorXd costs(K);
  pool_->parallel_for(K, [&](int i, int worker) {
    std::mt19937_64 rng(derive_seed(base, update_, i));
    PolicyParameters& eps = noise[i];
    eps.theta_S.resize(theta_.theta_S.rows(), theta_.theta_S.cols());
    noise_->sample(rng, eps.theta_L, eps.theta_S);
    const PolicyParameters sample{theta_.theta_L + eps.theta_L, theta_.theta_S + eps.theta_S};
    Rollout& r = workspaces_[worker]->rollout;
    run_rollout(p, sample, rng(), *workspaces_[worker], r);
    costs[i] = r.cost.total;
  });

  // The weighted mean of the samples, as theta plus the weighted mean of their noise (exact
  // where the noise is zero: locked components, a frozen shape), summed in a fixed order so
  // that it is the same for any thread count.
  const Eigen::VectorXd w = updater_->weights(costs);
  for (int i = 0; i < K; ++i) {
    theta_.theta_L += w[i] * noise[i].theta_L;
    theta_.theta_S += w[i] * noise[i].theta_S;
  }
  ++update_;
  return true;
}

std::shared_ptr<const Snapshot> IsoempOptimizer::run() {
  while (step()) {
  }
  return history_.back();
}

}  // namespace isoemp
