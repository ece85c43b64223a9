#include "optim/stomp_optimizer.h"

#include <random>

#include <Eigen/Cholesky>

#include "collision/collision_world.h"
#include "kinematics/forward_kinematics.h"
#include "optim/exploration_noise.h"
#include "optim/rigid_fit.h"
#include "optim/rollout.h"
#include "optim/worker_pool.h"
#include "policy/location_transform.h"

namespace isoemp {

struct StompOptimizer::Evaluation {
  Eigen::MatrixXd X_W;     // FK path
  Eigen::Isometry3d T_WD;  // where D is placed: T_WD0, or floating the path's best fit
  Eigen::MatrixXd X_D;     // FK path in D
  Eigen::VectorXd e;       // ||FK_t - T_WD X_H,t||
  Eigen::VectorXd local;   // the cost at each step
  CostBreakdown cost;
};

StompOptimizer::StompOptimizer(std::shared_ptr<const Problem> problem,
                               const StompSettings& settings, int threads)
    : problem_(std::move(problem)),
      settings_(settings),
      pool_(std::make_unique<WorkerPool>(threads)) {
  const Problem& p = *problem_;
  const int T = static_cast<int>(p.X_H.rows());
  const Eigen::MatrixXd Sigma = ExplorationNoise::smooth_covariance(T, true);
  factor_ = (settings_.sigma * settings_.sigma * Sigma).llt().matrixL();
  smoothing_ = Sigma;
  for (int c = 0; c < T; ++c) smoothing_.col(c) /= T * smoothing_.col(c).maxCoeff();
  const OptimizerSettings& o = p.optimizer;
  if (o.method == UpdaterMethod::kPi2) {
    updater_ = std::make_unique<Pi2Updater>(o.h);
  } else {
    updater_ = std::make_unique<RepsUpdater>(o.epsilon);
  }

  // The problem's cost split so that every term can be charged to a time step.
  const CostWeights& weights = p.cost.weights();
  tracking_weight_ = settings_.tracking_weight < 0.0 ? weights.w : settings_.tracking_weight;
  CostWeights only = {};
  only.w = only.v1 = only.v2 = only.v3 = only.joint_acceleration = only.v4 = 0.0;
  CostWeights step = only;
  step.v1 = weights.v1;
  step.v2 = weights.v2;
  step_cost_ = std::make_unique<CostModel>(p.cost);
  step_cost_->set_weights(step);
  CostWeights acceleration = only;
  acceleration.joint_acceleration = weights.joint_acceleration;
  acceleration_cost_ = std::make_unique<CostModel>(p.cost);
  acceleration_cost_->set_weights(acceleration);
  CostWeights via = only;
  via.v3 = weights.v3;
  for (const ViaPoint& v : p.cost.via_points()) {
    via_costs_.push_back(std::make_unique<CostModel>(via, std::make_shared<CollisionWorld>(),
                                                     p.cost.collision(), std::vector{v}, p.dt,
                                                     p.model));
    via_steps_.push_back(p.cost.step_at(v.time, T));
  }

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

void StompOptimizer::evaluate(const Eigen::MatrixXd& q, Evaluation& out,
                              const Eigen::Isometry3d* placement) const {
  const Problem& p = *problem_;
  const int T = static_cast<int>(q.rows());
  const int dof = static_cast<int>(q.cols());
  KinematicsWorkspace ws(*p.model);
  out.X_W.resize(T, 3);
  for (int t = 0; t < T; ++t) {
    forward_kinematics(*p.model, q.row(t).transpose(), ws);
    out.X_W.row(t) = ws.end.translation().transpose();
  }
  // Into D, so that the dissimilarity term measures ||FK_t - T_WD X_H,t|| (rigid: same norm).
  if (settings_.floating || placement) {
    out.T_WD = placement
                   ? *placement
                   : rigid_fit_distances(p.X_H, out.X_W, p.theta0.theta_L, p.exploration.locked);
    const Eigen::MatrixXd placed =
        (p.X_H * out.T_WD.linear().transpose()).rowwise() + out.T_WD.translation().transpose();
    out.e = (out.X_W - placed).rowwise().norm();
  } else {
    out.T_WD = T_WD0_;
    out.e = (out.X_W - X_H_W).rowwise().norm();
  }
  out.X_D = (out.X_W.rowwise() - out.T_WD.translation().transpose()) * out.T_WD.linear();
  out.local = tracking_weight_ * out.e;
  CostBreakdown& c = out.cost;
  c = CostBreakdown{};
  c.ik = out.local.sum();

  // Per-step terms on one-row trajectories, each step's own share.
  Eigen::MatrixXd h(1, 3), d(1, 3), w(1, 3), j(1, dof);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
  for (int t = 0; t < T; ++t) {
    h = p.X_H.row(t);
    d = out.X_D.row(t);
    w = out.X_W.row(t);
    j = q.row(t);
    const CostBreakdown b = step_cost_->evaluate({h, d, w, j, zero});
    c.dissimilarity += b.dissimilarity;
    c.collision += b.collision;
    out.local[t] += b.dissimilarity + b.collision;
  }
  // A joint acceleration on the three steps around t, charged to t.
  if (acceleration_cost_->weights().joint_acceleration != 0.0) {
    Eigen::MatrixXd h3(3, 3), d3(3, 3), w3(3, 3), j3(3, dof);
    const Eigen::VectorXd zero3 = Eigen::VectorXd::Zero(3);
    for (int t = 1; t + 1 < T; ++t) {
      h3 = p.X_H.middleRows(t - 1, 3);
      d3 = out.X_D.middleRows(t - 1, 3);
      w3 = out.X_W.middleRows(t - 1, 3);
      j3 = q.middleRows(t - 1, 3);
      const double a = acceleration_cost_->evaluate({h3, d3, w3, j3, zero3}).joint_acceleration;
      c.joint_acceleration += a;
      out.local[t] += a;
    }
  }
  const Eigen::VectorXd no_ik = Eigen::VectorXd::Zero(T);
  for (size_t i = 0; i < via_costs_.size(); ++i) {
    const double v = via_costs_[i]->evaluate({p.X_H, out.X_D, out.X_W, q, no_ik}).via_point;
    c.via_point += v;
    out.local[via_steps_[i]] += v;
  }
  c.total = c.ik + c.dissimilarity + c.collision + c.via_point + c.joint_acceleration;
}

CostBreakdown StompOptimizer::evaluate(const Eigen::MatrixXd& q, Eigen::VectorXd* local) const {
  Evaluation r;
  evaluate(q, r);
  if (local) *local = r.local;
  return r.cost;
}

bool StompOptimizer::step() {
  if (done_) return false;
  const Problem& p = *problem_;
  const std::uint64_t base = p.optimizer.seed;
  const int T = static_cast<int>(q_.rows());
  const int dof = static_cast<int>(q_.cols());

  Evaluation clean;
  evaluate(q_, clean);
  const Eigen::Isometry3d placement = clean.T_WD;  // the samples' letter when floating per step
  auto s = std::make_shared<Snapshot>();
  s->update = update_;
  s->theta = p.theta0;
  if (settings_.floating) s->theta.theta_L = transform_to_location(clean.T_WD);
  s->T_WD = clean.T_WD;
  s->X_D = std::move(clean.X_D);
  s->X_W = std::move(clean.X_W);
  s->q = q_;
  s->e = std::move(clean.e);
  s->cost = clean.cost;
  s->success = s->cost.total < p.optimizer.min_total_cost;
  s->converged = s->success;
  s->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  done_ = s->converged || update_ >= p.optimizer.updates;
  history_.push_back(s);
  for (OptimizationObserver* o : observers_) o->on_snapshot(s);
  if (done_) return false;

  const int K = p.optimizer.rollouts;
  std::vector<Eigen::MatrixXd> noise(K);
  Eigen::VectorXd costs(K);
  Eigen::MatrixXd local(T, K);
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
    evaluate(sample, r, settings_.floating && settings_.per_step ? &placement : nullptr);
    costs[i] = r.cost.total;
    local.col(i) = r.local;
  });
  if (settings_.per_step) {
    // Kalakrishnan et al. 2011, Table 1: weights per time step from that step's costs. Each
    // step's update is a weighted mean of in-limit samples, so it stays in the limits; M's
    // smoothing may leave them, hence the saturation.
    Eigen::MatrixXd delta = Eigen::MatrixXd::Zero(T, dof);
    for (int t = 0; t < T; ++t) {
      const Eigen::VectorXd w = updater_->weights(local.row(t).transpose());
      for (int i = 0; i < K; ++i) delta.row(t) += w[i] * noise[i].row(t);
    }
    if (settings_.smooth_update) {
      q_ += smoothing_ * delta;
      for (int t = 0; t < T; ++t) {
        Eigen::VectorXd row = q_.row(t).transpose();
        p.model->clamp(row);
        q_.row(t) = row.transpose();
      }
    } else {
      q_ += delta;
    }
  } else {
    const Eigen::VectorXd w = updater_->weights(costs);
    for (int i = 0; i < K; ++i) q_ += w[i] * noise[i];
  }
  ++update_;
  return true;
}

std::shared_ptr<const Snapshot> StompOptimizer::run() {
  while (step()) {
  }
  return history_.back();
}

}  // namespace isoemp
