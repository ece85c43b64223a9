#include "ik/trajectory_ik.h"

#include <algorithm>
#include <optional>

#include "kinematics/forward_kinematics.h"

namespace isoemp {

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
  std::optional<KinematicsWorkspace> own;  // only for solvers that do not share theirs
  step.q = q0;
  solver.start_path();
  for (int t = 0; t < T; ++t) {
    solver.solve(targets[t], step.q, step);  // the seed may alias the result
    result.q.row(t) = step.q.transpose();
    result.e[t] = step.error_norm;
    result.converged_steps += step.converged ? 1 : 0;
    result.iterations += step.iterations;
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
