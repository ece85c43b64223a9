#include "ik/trajectory_ik.h"

#include <algorithm>
#include <optional>

#include <Eigen/Cholesky>

#include "kinematics/forward_kinematics.h"
#include "kinematics/geometric_jacobian.h"

namespace isoemp {
namespace {

// Per-thread scratch of the predictor, so that tracking allocates nothing.
struct Scratch {
  Jacobian J;
  Eigen::VectorXd v;
};

// v <- J^T (J J^T + mu I)^-1 J v with J the task Jacobian at `ws` (M = 3: position rows;
// M = 6 with the orientation rows weighted): the part of the last joint step that moved the
// task. The null-space part is dropped: on a redundant arm it would otherwise carry on from
// step to step (nothing in a minimum-norm correction stops it) and drift the arm into its
// limits. mu keeps the projection bounded (eigenvalues s^2 / (s^2 + mu) <= 1) at singularities.
template <int M>
void task_projection(const RobotModel& model, const KinematicsWorkspace& ws, double w, Scratch& s) {
  constexpr double kMu = 1e-9;
  geometric_jacobian(model, ws, s.J);
  if constexpr (M == 6) s.J.bottomRows<3>() *= w;
  Eigen::Matrix<double, M, M> A = Eigen::Matrix<double, M, M>::Identity() * kMu;
  Eigen::Matrix<double, M, 1> Jv = Eigen::Matrix<double, M, 1>::Zero();
  for (int j = 0; j < s.J.cols(); ++j) {
    const Eigen::Matrix<double, M, 1> c = s.J.col(j).template head<M>();
    A.noalias() += c * c.transpose();
    Jv += c * s.v[j];
  }
  const Eigen::Matrix<double, M, 1> y = A.llt().solve(Jv);
  for (int j = 0; j < s.J.cols(); ++j) s.v[j] = s.J.col(j).template head<M>().dot(y);
}

}  // namespace

void track_trajectory(IkSolver& solver, const std::vector<Eigen::Isometry3d>& targets,
                      const Eigen::Ref<const Eigen::VectorXd>& q0, TrajectoryIkResult& result,
                      IkResult& step, const TrackingOptions& options) {
  const int T = static_cast<int>(targets.size());
  const RobotModel& model = solver.model();
  const int n = model.dof();
  result.q.resize(T, n);
  result.e.resize(T);
  result.converged_steps = 0;
  result.iterations = 0;
  const bool keep_frames = options.keep_frames;
  if (keep_frames) result.joint_frames.resize(static_cast<size_t>(T) * n);
  thread_local Scratch s;
  s.J.resize(6, n);
  s.v.resize(n);
  std::optional<KinematicsWorkspace> own;  // only for solvers that do not share theirs
  step.q = q0;
  bool extrapolate = false;     // steps t-1 and t-2 converged
  bool last_converged = false;  // step t-1 converged
  for (int t = 0; t < T; ++t) {
    const KinematicsWorkspace* at_last = solver.result_kinematics();
    if (extrapolate && options.extrapolate && at_last) {
      s.v = step.q - result.q.row(t - 2).transpose();
      if (solver.options().mode == IkMode::kPose) {
        task_projection<6>(model, *at_last, solver.options().orientation_weight, s);
      } else {
        task_projection<3>(model, *at_last, 1.0, s);
      }
      step.q += s.v;
    }
    solver.solve(targets[t], step.q, step);  // the seed may alias the result
    result.q.row(t) = step.q.transpose();
    result.e[t] = step.error_norm;
    result.converged_steps += step.converged ? 1 : 0;
    result.iterations += step.iterations;
    extrapolate = last_converged && step.converged;
    last_converged = step.converged;
    if (keep_frames) {
      const KinematicsWorkspace* ws = solver.result_kinematics();
      if (ws == nullptr) {
        if (!own) own.emplace(model);
        forward_kinematics(model, step.q, *own);
        ws = &*own;
      }
      std::copy(ws->joint_frames.begin(), ws->joint_frames.end(),
                result.joint_frames.begin() + static_cast<size_t>(t) * n);
    }
  }
}

TrajectoryIkResult track_trajectory(IkSolver& solver, const std::vector<Eigen::Isometry3d>& targets,
                                    const Eigen::Ref<const Eigen::VectorXd>& q0) {
  TrajectoryIkResult result;
  IkResult step;
  track_trajectory(solver, targets, q0, result, step);
  return result;
}

}  // namespace isoemp
