#include "ik/levenberg_marquardt_ik.h"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "ik/ik_result_fill.h"
#include "ik/pose_error.h"
#include "ik/random_configuration.h"
#include "kinematics/forward_kinematics.h"

namespace isoemp {
namespace {
// Damping starts at a tenth of ||e||^2 (Sugihara's scaling: near Gauss-Newton close to a
// solution, cautious far from it) and adapts by accepted and rejected steps.
constexpr double kLambdaFromError = 0.1;
constexpr double kLambdaMin = 1e-12;
constexpr double kLambdaMax = 1e8;
// Stall: consecutive accepted steps that each improve ||e||^2 by less than this fraction.
// While restarts remain a slow attempt is cut early (a fresh random start is cheaper than
// creeping out of a poor basin); the last attempt only stops when progress has died.
constexpr double kStallImprovementWithRestarts = 0.1;
constexpr int kStallStepsWithRestarts = 2;
constexpr double kStallImprovementLast = 1e-3;
constexpr int kStallStepsLast = 2;

// dq = J^T (J J^T + lambda I)^-1 e: the damped least-squares step in its m x m form, written
// column by column so that every product has a fixed size (Eigen's dynamic-width products
// cost more than the arithmetic here).
template <int M, class JacobianRows>
void damped_step(const JacobianRows& J, const Eigen::Matrix<double, M, 1>& e, double lambda,
                 Eigen::VectorXd& dq) {
  Eigen::Matrix<double, M, M> A = Eigen::Matrix<double, M, M>::Identity() * lambda;
  for (int j = 0; j < J.cols(); ++j) {
    const Eigen::Matrix<double, M, 1> c = J.col(j);
    A.noalias() += c * c.transpose();
  }
  const Eigen::Matrix<double, M, 1> y = A.llt().solve(e);
  for (int j = 0; j < J.cols(); ++j) dq[j] = J.col(j).dot(y);
}

}  // namespace

LevenbergMarquardtIk::LevenbergMarquardtIk(const RobotModel& model, const IkOptions& options)
    : IkSolver(model, options),
      ws_(model),
      ws_try_(model),
      J_(6, model.dof()),
      q_(model.dof()),
      q_try_(model.dof()),
      dq_(model.dof()),
      best_q_(model.dof()),
      rng_(options.seed) {}

std::unique_ptr<IkSolver> LevenbergMarquardtIk::clone() const {
  return std::make_unique<LevenbergMarquardtIk>(model_, options_);
}

template <int M>
double LevenbergMarquardtIk::attempt(const Eigen::Isometry3d& target, bool last, int& iterations) {
  using Vector = Eigen::Matrix<double, M, 1>;
  const double w = options_.orientation_weight;
  const double tolerance_sq = options_.tolerance * options_.tolerance;

  // Warm starts usually begin at the previous answer, whose kinematics ws_ still holds.
  if (!ws_valid_ || q_ != ws_q_) forward_kinematics(model_, q_, ws_);
  Vector e = weighted_pose_error<M>(target, ws_.end, w);
  double E = e.squaredNorm();
  double lambda = std::max(kLambdaFromError * E, kLambdaMin);
  const double stall_improvement = last ? kStallImprovementLast : kStallImprovementWithRestarts;
  const int stall_steps = last ? kStallStepsLast : kStallStepsWithRestarts;
  int slow_steps = 0;
  for (int it = 0; it < options_.max_iterations && E >= tolerance_sq; ++it) {
    ++iterations;
    geometric_jacobian(model_, ws_, J_);
    if constexpr (M == 6) J_.bottomRows<3>() *= w;
    auto Jm = J_.topRows<M>();
    damped_step<M>(Jm, e, lambda, dq_);
    // Joints resting on a limit that the step pushes further out would only be clamped back
    // and stall the search; lock them (zero their columns) and let the others do the work.
    bool locked = false;
    for (int j = 0; j < model_.dof(); ++j) {
      const Joint& joint = model_.joints()[j];
      if ((q_[j] <= joint.lower && dq_[j] < 0.0) || (q_[j] >= joint.upper && dq_[j] > 0.0)) {
        Jm.col(j).setZero();
        locked = true;
      }
    }
    if (locked) damped_step<M>(Jm, e, lambda, dq_);
    q_try_ = q_ + dq_;
    model_.clamp(q_try_);
    forward_kinematics(model_, q_try_, ws_try_);
    const Vector e_try = weighted_pose_error<M>(target, ws_try_.end, w);
    const double E_try = e_try.squaredNorm();
    if (E_try < E) {
      slow_steps = (E - E_try < stall_improvement * E) ? slow_steps + 1 : 0;
      q_.swap(q_try_);
      std::swap(ws_, ws_try_);
      e = e_try;
      E = E_try;
      lambda = std::max(lambda * 0.1, kLambdaMin);
      if (slow_steps >= stall_steps) break;
    } else {
      lambda *= 10.0;
      if (lambda > kLambdaMax) break;
    }
  }
  return E;
}

void LevenbergMarquardtIk::solve(const Eigen::Isometry3d& target,
                                 const Eigen::Ref<const Eigen::VectorXd>& seed, IkResult& result) {
  const bool pose = options_.mode == IkMode::kPose;
  const double tolerance_sq = options_.tolerance * options_.tolerance;
  q_ = seed;
  model_.clamp(q_);
  int iterations = 0;
  double best = std::numeric_limits<double>::infinity();
  int restarts = 0;
  for (int round = 0; round <= options_.restarts; ++round) {
    if (round > 0) {
      random_configuration(model_, rng_, q_);
      ++restarts;
    }
    const bool last = round == options_.restarts;
    const double E =
        pose ? attempt<6>(target, last, iterations) : attempt<3>(target, last, iterations);
    if (E < best) {
      best = E;
      best_q_ = q_;
      best_end_ = ws_.end;  // attempt() leaves ws_ at q_
    }
    if (best < tolerance_sq) break;
  }
  ws_q_ = q_;  // ws_ holds the kinematics of the last attempt's q_
  ws_valid_ = true;
  fill_ik_result(options_, target, best_q_, best_end_, result);
  result.iterations = iterations;
  result.restarts = restarts;
}

}  // namespace isoemp
