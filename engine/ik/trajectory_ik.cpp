#include "ik/trajectory_ik.h"

namespace isoemp {

void track_trajectory(IkSolver& solver, const std::vector<Eigen::Isometry3d>& targets,
                      const Eigen::Ref<const Eigen::VectorXd>& q0, TrajectoryIkResult& result,
                      IkResult& step) {
  const int T = static_cast<int>(targets.size());
  const int n = solver.model().dof();
  result.q.resize(T, n);
  result.e.resize(T);
  result.converged_steps = 0;
  result.iterations = 0;
  step.q = q0;
  for (int t = 0; t < T; ++t) {
    solver.solve(targets[t], step.q, step);  // the seed may alias the result
    result.q.row(t) = step.q.transpose();
    result.e[t] = step.error_norm;
    result.converged_steps += step.converged ? 1 : 0;
    result.iterations += step.iterations;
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
