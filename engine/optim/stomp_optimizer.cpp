#include "optim/stomp_optimizer.h"

#include <random>

#include <Eigen/Cholesky>

#include "kinematics/forward_kinematics.h"
#include "optim/exploration_noise.h"
#include "optim/rollout.h"
#include "optim/worker_pool.h"
#include "policy/location_transform.h"

namespace isoemp {

struct StompOptimizer::Evaluation {
  Eigen::MatrixXd X_W;  // FK path
  Eigen::MatrixXd X_D;  // FK path in D
  CostBreakdown cost;
};

StompOptimizer::StompOptimizer(std::shared_ptr<const Problem> problem,
                               const StompSettings& settings, int threads)
    : problem_(std::move(problem)),
      settings_(settings),
      pool_(std::make_unique<WorkerPool>(threads)) {
  const Problem& p = *problem_;
  const int T = static_cast<int>(p.X_H.rows());
  const Eigen::MatrixXd cov =
      settings_.sigma * settings_.sigma * ExplorationNoise::smooth_covariance(T, true);
  factor_ = cov.llt().matrixL();
  const OptimizerSettings& o = p.optimizer;
  if (o.method == UpdaterMethod::kPi2) {
    updater_ = std::make_unique<Pi2Updater>(o.h);
  } else {
    updater_ = std::make_unique<RepsUpdater>(o.epsilon);
  }
  cost_ = std::make_unique<CostModel>(p.cost);
  CostWeights weights = p.cost.weights();
  weights.v1 = settings_.distance_weight < 0.0 ? weights.v1 : settings_.distance_weight;
  cost_->set_weights(weights);
  T_WD0_ = location_to_transform(p.theta0.theta_L);
  X_H_W = (p.X_H * T_WD0_.linear().transpose()).rowwise() + T_WD0_.translation().transpose();
  // The start: ISOEMP's first clean roll-out, i.e. IK tracking of the initial placement.
  RolloutWorkspace ws(p);
  Rollout initial;
  run_rollout(p, p.theta0, derive_seed(o.seed, 0, ~0ull), ws, initial);
  q_ = initial.ik.q;
  start_ = std::chrono::steady_clock::now();
}

StompOptimizer::~StompOptimizer() = default;

void StompOptimizer::add_observer(OptimizationObserver* observer) {
  observers_.push_back(observer);
}

void StompOptimizer::evaluate(const Eigen::MatrixXd& q, Evaluation& out) const {
  const Problem& p = *problem_;
  const int T = static_cast<int>(q.rows());
  KinematicsWorkspace ws(*p.model);
  out.X_W.resize(T, 3);
  for (int t = 0; t < T; ++t) {
    forward_kinematics(*p.model, q.row(t).transpose(), ws);
    out.X_W.row(t) = ws.end.translation().transpose();
  }
  // Into D, so that the dissimilarity term measures ||FK_t - T_WD0 X_H,t|| (rigid: same norm).
  out.X_D = (out.X_W.rowwise() - T_WD0_.translation().transpose()) * T_WD0_.linear();
  const Eigen::VectorXd e = Eigen::VectorXd::Zero(T);
  out.cost = cost_->evaluate({p.X_H, out.X_D, out.X_W, q, e});
}

bool StompOptimizer::step() {
  if (done_) return false;
  const Problem& p = *problem_;
  const std::uint64_t base = p.optimizer.seed;
  const int T = static_cast<int>(q_.rows());
  const int dof = static_cast<int>(q_.cols());

  Evaluation clean;
  evaluate(q_, clean);
  auto s = std::make_shared<Snapshot>();
  s->update = update_;
  s->theta = p.theta0;
  s->T_WD = T_WD0_;
  s->X_D = std::move(clean.X_D);
  s->X_W = std::move(clean.X_W);
  s->q = q_;
  s->e = (s->X_W - X_H_W).rowwise().norm();
  s->cost = clean.cost;
  s->converged = s->cost.total < p.optimizer.min_total_cost;
  s->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  done_ = s->converged || update_ >= p.optimizer.updates;
  history_.push_back(s);
  for (OptimizationObserver* o : observers_) o->on_snapshot(s);
  if (done_) return false;

  const int K = p.optimizer.rollouts;
  std::vector<Eigen::MatrixXd> noise(K);
  Eigen::VectorXd costs(K);
  pool_->parallel_for(K, [&](int i, int) {
    std::mt19937_64 rng(derive_seed(base, update_, i));
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::MatrixXd z(T, dof);
    for (int c = 0; c < dof; ++c) {
      for (int r = 0; r < T; ++r) z(r, c) = normal(rng);
    }
    Eigen::MatrixXd sample = q_ + factor_ * z;
    for (int t = 0; t < T; ++t) {
      Eigen::VectorXd row = sample.row(t).transpose();
      p.model->clamp(row);
      sample.row(t) = row.transpose();
    }
    // The saturated noise: the weighted mean of in-limit samples stays in the limits.
    noise[i] = sample - q_;
    Evaluation r;
    evaluate(sample, r);
    costs[i] = r.cost.total;
  });
  const Eigen::VectorXd w = updater_->weights(costs);
  for (int i = 0; i < K; ++i) q_ += w[i] * noise[i];
  ++update_;
  return true;
}

std::shared_ptr<const Snapshot> StompOptimizer::run() {
  while (step()) {
  }
  return history_.back();
}

}  // namespace isoemp
