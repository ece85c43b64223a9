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
  // Only when asked for (track_trajectory's keep_frames): joint i's frame at q_t, as
  // forward_kinematics leaves it in KinematicsWorkspace::joint_frames, at [t * dof + i].
  std::vector<Eigen::Isometry3d> joint_frames;
};

// Solves each target in turn. Step 1 starts from q0; step 2 from step 1's answer; every later
// step from the linear extrapolation of the last two answers, 2 q_{t-1} - q_{t-2}, when both
// converged (on a smooth path its error is second order in the step, so the solver usually
// needs one iteration), else from the last answer. A step that cannot be reached keeps its
// best residual. `step` is scratch that callers may reuse across calls. With keep_frames the
// joint frames of every step are kept too (from the solver's own last kinematics where it
// holds them), for costs that place the links.
void track_trajectory(IkSolver& solver, const std::vector<Eigen::Isometry3d>& targets,
                      const Eigen::Ref<const Eigen::VectorXd>& q0, TrajectoryIkResult& result,
                      IkResult& step, bool keep_frames = false);

TrajectoryIkResult track_trajectory(IkSolver& solver, const std::vector<Eigen::Isometry3d>& targets,
                                    const Eigen::Ref<const Eigen::VectorXd>& q0);

}  // namespace isoemp
