#include "ik/levenberg_marquardt_ik.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
// Damping after an accepted and after a rejected step. Shrinking by 0.3 rather than 0.1
// takes fewer iterations: 21 % fewer on golf_lwr4's roll-outs, 5 % fewer from random seeds
// (a fast shrink overshoots into steps that are then rejected). An accepted step right after
// a rejected one keeps its damping: the rejection has just shown that less fails.
constexpr double kLambdaAfterAccepted = 0.3;
constexpr double kLambdaAfterRejected = 10.0;
// A residual above this many times the tolerance (a target out of reach) hands its final
// damping on to the next step of a path. Below it the next target is likely reachable, and an
// inherited damping would only slow the steps there into a stall. A step that gave up (its
// damping passed kLambdaMax: no step it could take improved) hands on nothing: the next step
// began at about 1e9, each of its steps moved q by e / 1e9, it stalled at once with its
// damping shrunk by 0.3 per step, and so on for some ten steps of the path after every
// excursion out of reach, the arm frozen at the edge while the target came back (the letter's
// paper search: final mean cost 35.9 -> 149.9).
constexpr double kFarFromTolerance = 10.0;
// Stall: consecutive accepted steps that each improve ||e||^2 by less than this fraction.
// While restarts remain a slow attempt is cut early (a fresh random start is cheaper than
// creeping out of a poor basin); the last attempt only stops when progress has died.
constexpr double kStallImprovementWithRestarts = 0.1;
constexpr int kStallStepsWithRestarts = 2;
constexpr double kStallImprovementLast = 1e-3;
constexpr int kStallStepsLast = 2;

// x within [lower, upper]: RobotModel::clamp for one joint, from the limits at hand.
inline double clamped(double x, double lower, double upper) {
  return std::min(std::max(x, lower), upper);
}

// A y = e for a symmetric positive definite 3x3 A, by its adjugate: a closed form without
// the branches and square roots of a Cholesky factorization (position mode's every step).
inline Eigen::Vector3d solve_spd3(const Eigen::Matrix3d& A, const Eigen::Vector3d& e) {
  const double a = A(0, 0), b = A(1, 0), c = A(2, 0), d = A(1, 1), f = A(2, 1), g = A(2, 2);
  const double c00 = d * g - f * f, c01 = c * f - b * g, c02 = b * f - c * d;
  const double c11 = a * g - c * c, c12 = b * c - a * f, c22 = a * d - b * b;
  const double inv_det = 1.0 / (a * c00 + b * c01 + c * c02);
  // Scaled coordinate by coordinate (inv_det times a Vector3d put the sums on the stack).
  return Eigen::Vector3d(inv_det * (c00 * e[0] + c01 * e[1] + c02 * e[2]),
                         inv_det * (c01 * e[0] + c11 * e[1] + c12 * e[2]),
                         inv_det * (c02 * e[0] + c12 * e[1] + c22 * e[2]));
}

// A y = e for a symmetric positive definite M x M A, by A = L D L^T with loops of fixed
// length the compiler unrolls: pose mode's every step. Eigen's LLT at 6 x 6 runs its general
// blocked code and took a third of a random-seed solve.
template <int M>
void solve_spd(Eigen::Matrix<double, M, M>& A, Eigen::Matrix<double, M, 1>& y) {
  // L below the diagonal of A, D on it; A is overwritten, y becomes the solution.
#pragma GCC unroll 6
  for (int j = 0; j < M; ++j) {
    double d = A(j, j);
#pragma GCC unroll 6
    for (int k = 0; k < j; ++k) d -= A(j, k) * A(j, k) * A(k, k);
    A(j, j) = d;
    const double inv_d = 1.0 / d;
#pragma GCC unroll 6
    for (int i = j + 1; i < M; ++i) {
      double s = A(i, j);
#pragma GCC unroll 6
      for (int k = 0; k < j; ++k) s -= A(i, k) * A(j, k) * A(k, k);
      A(i, j) = s * inv_d;
    }
  }
#pragma GCC unroll 6
  for (int i = 1; i < M; ++i) {
#pragma GCC unroll 6
    for (int k = 0; k < i; ++k) y[i] -= A(i, k) * y[k];
  }
#pragma GCC unroll 6
  for (int i = 0; i < M; ++i) y[i] /= A(i, i);
#pragma GCC unroll 6
  for (int i = M - 2; i >= 0; --i) {
#pragma GCC unroll 6
    for (int k = i + 1; k < M; ++k) y[i] -= A(k, i) * y[k];
  }
}

// Column j of a 6 x n Jacobian's storage, its first M rows. The hot loops below reach the
// Jacobian, the configurations and the workspace through pointers held in locals: Eigen's
// vector stores may alias anything, so every read through a member (a size, a data pointer)
// would be redone after each store.
template <int M>
using JacobianColumn = Eigen::Map<Eigen::Matrix<double, M, 1>>;
template <int M>
using ConstJacobianColumn = Eigen::Map<const Eigen::Matrix<double, M, 1>>;

// The rows of the geometric Jacobian that the task error has (M = 3: position only), the
// orientation rows scaled by the orientation weight w: one pass over the joint frames.
template <int M>
void task_jacobian(const RobotModel& model, const KinematicsWorkspace& ws, double w, double* J) {
  const Eigen::Vector3d p_end = ws.end.translation();
  const int n = model.dof();
  const Joint* const joints = model.joints().data();
  const Eigen::Vector3d* const axes = ws.axes.data();
  const Eigen::Isometry3d* const frames = ws.joint_frames.data();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& z = axes[i];
    JacobianColumn<6> column(J + 6 * i);
    if (joints[i].is_revolute()) {
      column.head<3>() = z.cross(p_end - frames[i].translation());
      if constexpr (M == 6) column.tail<3>() = w * z;
    } else {
      column.head<3>() = z;
      if constexpr (M == 6) column.tail<3>().setZero();
    }
  }
}

// dq = J^T (J J^T + lambda I)^-1 e: the damped least-squares step in its m x m form, written
// column by column so that every product has a fixed size (Eigen's dynamic-width products
// cost more than the arithmetic here). J: the 6 x n Jacobian's storage, of which the first M
// rows count.
template <int M>
void damped_step(const double* J, int n, const Eigen::Matrix<double, M, 1>& e, double lambda,
                 double* dq) {
  // Only the lower triangle of J J^T, which is all the solves read: 6 products a column
  // instead of 9 in position mode, 21 instead of 36 in pose mode.
  Eigen::Matrix<double, M, M> A = Eigen::Matrix<double, M, M>::Identity() * lambda;
  for (int j = 0; j < n; ++j) {
    const Eigen::Matrix<double, M, 1> c = ConstJacobianColumn<M>(J + 6 * j);
#pragma GCC unroll 6
    for (int s = 0; s < M; ++s) {
#pragma GCC unroll 6
      for (int r = s; r < M; ++r) A(r, s) += c[r] * c[s];
    }
  }
  if constexpr (M == 3) {
    // Eigen's dot, (c_0 y_0 + c_1 y_1) + c_2 y_2, written out on y's coordinates in
    // registers. With Eigen's expressions here and in solve_spd3, y went through the stack:
    // two 8-byte stores, then a 16-byte load that cannot be forwarded from them and waits
    // for the cache (4 % of a golf_lwr4 run).
    const Eigen::Vector3d y = solve_spd3(A, e);
    const double y0 = y[0], y1 = y[1], y2 = y[2];
    for (int j = 0; j < n; ++j) {
      const double* c = J + 6 * j;
      dq[j] = (c[0] * y0 + c[1] * y1) + c[2] * y2;
    }
  } else {
    Eigen::Matrix<double, M, 1> y = e;
    solve_spd<M>(A, y);
    for (int j = 0; j < n; ++j) dq[j] = ConstJacobianColumn<M>(J + 6 * j).dot(y);
  }
}

}  // namespace

LevenbergMarquardtIk::LevenbergMarquardtIk(const RobotModel& model, const IkOptions& options)
    : IkSolver(model, options),
      workspaces_{KinematicsWorkspace(model), KinematicsWorkspace(model)},
      J_(6, model.dof()),
      q_(model.dof()),
      q_try_(model.dof()),
      dq_(model.dof()),
      best_q_(model.dof()),
      lower_(model.lower_limits()),
      upper_(model.upper_limits()),
      ws_q_(model.dof()),
      before_q_(model.dof()),
      seed_q_(model.dof()),
      rng_(options.seed) {}

std::unique_ptr<IkSolver> LevenbergMarquardtIk::clone() const {
  return std::make_unique<LevenbergMarquardtIk>(model_, options_);
}

template <int M>
double LevenbergMarquardtIk::attempt(const Eigen::Isometry3d& target, bool ws_at_q, bool last,
                                     bool curved, double lambda_floor, int& iterations) {
  using Vector = Eigen::Matrix<double, M, 1>;
  const double w = options_.orientation_weight;
  const double tolerance_sq = options_.tolerance * options_.tolerance;

  if (!ws_at_q) forward_kinematics(model_, q_, *ws_);
  Vector e = weighted_pose_error<M>(target, ws_->end, w);
  double E = e.squaredNorm();
  double lambda = std::max({kLambdaFromError * E, lambda_floor, kLambdaMin});
  const double stall_improvement = last ? kStallImprovementLast : kStallImprovementWithRestarts;
  const int stall_steps = last ? kStallStepsLast : kStallStepsWithRestarts;
  int slow_steps = 0;
  bool rejected = false;   // the last step was rejected
  bool J_current = false;  // J_ holds the Jacobian at q_ (a rejected step leaves q_ as it was)
  const int n = model_.dof();
  double* const J = J_.data();
  const double* const lower = lower_.data();
  const double* const upper = upper_.data();
  for (int it = 0; it < options_.max_iterations && E >= tolerance_sq; ++it) {
    ++iterations;
    if (!J_current) task_jacobian<M>(model_, *ws_, w, J);
    J_current = true;
    // q_ and q_try_ trade storage on every accepted step.
    const double* const q = q_.data();
    double* const q_try = q_try_.data();
    double* const dq = dq_.data();
    // The first step aims at e less the curvature the last step of the path met (see the
    // header); the others at e.
    Vector e_step = e;
    if constexpr (M == 3) {
      if (curved) {
        const double* const before_q = before_q_.data();
        Vector half_curvature = before_p_ - ws_->end.translation();
        for (int j = 0; j < n; ++j) {
          dq[j] = q[j] - before_q[j];
          half_curvature += ConstJacobianColumn<M>(J + 6 * j) * dq[j];
        }
        e_step -= half_curvature;
      }
    }
    damped_step<M>(J, n, e_step, lambda, dq);
    // Joints resting on a limit that the step pushes further out would only be clamped back
    // and stall the search; lock them (zero their columns) and let the others do the work.
    // The clamped trial step in the same pass, joint by joint: a vectorized clamp's 16-byte
    // loads of dq could not be forwarded from damped_step's 8-byte stores.
    bool locked = false;
    for (int j = 0; j < n; ++j) {
      if ((q[j] <= lower[j] && dq[j] < 0.0) || (q[j] >= upper[j] && dq[j] > 0.0)) {
        JacobianColumn<M>(J + 6 * j).setZero();
        locked = true;
        J_current = false;
      }
      q_try[j] = clamped(q[j] + dq[j], lower[j], upper[j]);
    }
    if (locked) {
      damped_step<M>(J, n, e_step, lambda, dq);
      for (int j = 0; j < n; ++j) q_try[j] = clamped(q[j] + dq[j], lower[j], upper[j]);
    }
    forward_kinematics(model_, q_try_, *ws_try_);
    const Vector e_try = weighted_pose_error<M>(target, ws_try_->end, w);
    const double E_try = e_try.squaredNorm();
    if (E_try < E) {
      curved = false;
      slow_steps = (E - E_try < stall_improvement * E) ? slow_steps + 1 : 0;
      q_.swap(q_try_);
      std::swap(ws_, ws_try_);  // by pointer: no copy between the kinematics and the Jacobian
      J_current = false;
      e = e_try;
      E = E_try;
      if (!rejected) lambda = std::max(lambda * kLambdaAfterAccepted, kLambdaMin);
      rejected = false;
      if (slow_steps >= stall_steps) break;
    } else if (curved) {
      curved = false;  // a wrong prediction: the plain step next, at the same damping
    } else {
      lambda *= kLambdaAfterRejected;
      rejected = true;
      if (lambda > kLambdaMax) break;
    }
  }
  path_.end_lambda = lambda;
  return E;
}

void LevenbergMarquardtIk::solve(const Eigen::Isometry3d& target,
                                 const Eigen::Ref<const Eigen::VectorXd>& seed, IkResult& result) {
  const bool pose = options_.mode == IkMode::kPose;
  const double tolerance_sq = options_.tolerance * options_.tolerance;
  for (int j = 0; j < model_.dof(); ++j) q_[j] = clamped(seed[j], lower_[j], upper_[j]);
  // Warm starts usually begin at the previous answer, whose kinematics ws_ still holds.
  const bool seed_at_ws = ws_valid_ && q_ == ws_q_;
  // The next step of a path: the seed is the last answer (ws_ holds its kinematics). From
  // an answer out of reach the damping carries on; from a converged one that itself
  // continued from a converged one, their difference predicts this step's curvature.
  const bool next_step = path_.last_answer && ws_is_result_ && seed_at_ws;
  const bool continues = next_step && path_.last_converged;
  const bool curved = !pose && continues && path_.last_continued;
  const double lambda_floor =
      next_step && path_.last_far && path_.end_lambda <= kLambdaMax ? path_.end_lambda : 0.0;
  const Eigen::Vector3d seed_p = ws_->end.translation();
  if (continues) seed_q_ = q_;
  int iterations = 0;
  double best = std::numeric_limits<double>::infinity();
  int restarts = 0;
  int best_round = 0;
  for (int round = 0; round <= options_.restarts; ++round) {
    if (round > 0) {
      random_configuration(model_, rng_, q_);
      ++restarts;
    }
    const bool last = round == options_.restarts;
    const bool first = round == 0;
    const double floor = first ? lambda_floor : 0.0;
    const bool ws_at_q = first && seed_at_ws;
    const double E = pose ? attempt<6>(target, ws_at_q, last, false, floor, iterations)
                          : attempt<3>(target, ws_at_q, last, curved && first, floor, iterations);
    if (E < best) {
      best = E;
      best_q_ = q_;
      best_end_ = ws_->end;  // attempt() leaves ws_ at q_
      best_round = round;
    }
    if (best < tolerance_sq) break;
  }
  const bool converged = best < tolerance_sq;
  path_.last_answer = true;
  path_.last_continued = continues && converged;
  if (path_.last_continued) {
    before_q_.swap(seed_q_);
    before_p_ = seed_p;
  }
  path_.last_converged = converged;
  path_.last_far = best > kFarFromTolerance * kFarFromTolerance * tolerance_sq;
  // ws_ holds the kinematics of the last attempt's q_; q_ is free until the next seed.
  ws_q_.swap(q_);
  ws_valid_ = true;
  ws_is_result_ = best_round == restarts;
  fill_ik_result(options_, target, best_q_, best_end_, result);
  result.iterations = iterations;
  result.restarts = restarts;
}

}  // namespace isoemp
