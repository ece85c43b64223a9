#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ik/ik_result.h"
#include "ik/ik_solver.h"

namespace isoemp {

struct TrajectoryIkResult {
  Eigen::MatrixXd q;  // T x dof, row t the configuration for step t
  Eigen::VectorXd e;  // T, e_t: the smallest residual norm reached at step t (paper eq. 6)
  int converged_steps = 0;
  int iterations = 0;  // total over all steps
};

// Solves each target in turn, warm-started from the previous step's solution (q0 for the
// first). A step that cannot be reached keeps its best residual and the next step starts
// from its best configuration. `step` is scratch that callers may reuse across calls.
void track_trajectory(IkSolver& solver, const std::vector<Eigen::Isometry3d>& targets,
                      const Eigen::Ref<const Eigen::VectorXd>& q0, TrajectoryIkResult& result,
                      IkResult& step);

TrajectoryIkResult track_trajectory(IkSolver& solver, const std::vector<Eigen::Isometry3d>& targets,
                                    const Eigen::Ref<const Eigen::VectorXd>& q0);

}  // namespace isoemp
