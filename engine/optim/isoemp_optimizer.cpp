#include "optim/isoemp_optimizer.h"

#include "optim/exploration_noise.h"
#include "optim/rollout.h"
#include "optim/worker_pool.h"

namespace isoemp {

IsoempOptimizer::IsoempOptimizer(std::shared_ptr<const Problem> problem, int threads)
    : problem_(std::move(problem)), pool_(std::make_unique<WorkerPool>(threads)) {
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
  theta_ = problem_->theta0;
  start_ = std::chrono::steady_clock::now();
}

IsoempOptimizer::~IsoempOptimizer() = default;

int IsoempOptimizer::threads() const { return pool_->size(); }

void IsoempOptimizer::add_observer(OptimizationObserver* observer) {
  observers_.push_back(observer);
}

bool IsoempOptimizer::step() {
  if (done_) return false;
  const Problem& p = *problem_;
  const std::uint64_t base = p.optimizer.seed;

  // The clean roll-out; its restarts use index 0 of a stream no noisy roll-out shares.
  Rollout clean;
  run_rollout(p, theta_, derive_seed(base, update_, ~0ull), *workspaces_[0], clean);
  auto snapshot = std::make_shared<Snapshot>();
  snapshot->update = update_;
  snapshot->theta = theta_;
  snapshot->T_WD = clean.T_WD;
  snapshot->X_D = std::move(clean.X_D);
  snapshot->X_W = std::move(clean.X_W);
  snapshot->q = std::move(clean.ik.q);
  snapshot->e = std::move(clean.ik.e);
  snapshot->cost = clean.cost;
  snapshot->converged = clean.cost.total < p.optimizer.min_total_cost;
  snapshot->seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  done_ = snapshot->converged || update_ >= p.optimizer.updates;
  history_.push_back(snapshot);
  for (OptimizationObserver* o : observers_) o->on_snapshot(snapshot);
  if (done_) return false;

  // Noisy roll-outs in parallel: each writes only its own slot.
  const int K = p.optimizer.rollouts;
  std::vector<PolicyParameters> samples(K);
  Eigen::VectorXd costs(K);
  pool_->parallel_for(K, [&](int i, int worker) {
    std::mt19937_64 rng(derive_seed(base, update_, i));
    LocationParameters eps_L;
    Eigen::MatrixXd eps_S(theta_.theta_S.rows(), theta_.theta_S.cols());
    noise_->sample(rng, eps_L, eps_S);
    samples[i].theta_L = theta_.theta_L + eps_L;
    samples[i].theta_S = theta_.theta_S + eps_S;
    Rollout r;
    run_rollout(p, samples[i], rng(), *workspaces_[worker], r);
    costs[i] = r.cost.total;
  });

  // The weighted mean in a fixed order, so that the sum is the same for any thread count.
  const Eigen::VectorXd w = updater_->weights(costs);
  PolicyParameters next;
  next.theta_L.setZero();
  next.theta_S = Eigen::MatrixXd::Zero(theta_.theta_S.rows(), theta_.theta_S.cols());
  for (int i = 0; i < K; ++i) {
    next.theta_L += w[i] * samples[i].theta_L;
    next.theta_S += w[i] * samples[i].theta_S;
  }
  for (int c = 0; c < 6; ++c) {
    if (p.exploration.locked[c]) next.theta_L[c] = theta_.theta_L[c];
  }
  theta_ = std::move(next);
  ++update_;
  return true;
}

std::shared_ptr<const Snapshot> IsoempOptimizer::run() {
  while (step()) {
  }
  return history_.back();
}

}  // namespace isoemp
