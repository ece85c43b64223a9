#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ik/ik_result.h"
#include "ik/ik_solver.h"

namespace isoemp {

// The IK tracking of a path: q_1:T and the residuals e_1:T the cost C_IK sums.
struct TrajectoryIkResult {
  Eigen::MatrixXd q;  // T x dof, row t the configuration for step t
  Eigen::VectorXd e;  // T, e_t: the smallest residual norm reached at step t (paper eq. 6)
  int converged_steps = 0;
  int iterations = 0;  // total over all steps
  // Only when asked for (TrackingOptions::keep_frames): joint i's frame at q_t, as
  // forward_kinematics leaves it in KinematicsWorkspace::joint_frames, at [t * dof + i].
  std::vector<Eigen::Isometry3d> joint_frames;
};

// What track_trajectory keeps besides q and e.
struct TrackingOptions {
  // Keep every step's joint frames (from the solver's own last kinematics where it holds
  // them), for costs that place the links.
  bool keep_frames = false;
};

// Solves each target in turn, warm-started from the previous step's answer (q0 for the
// first), as one path of the solver (IkSolver::start_path). A step that cannot be reached
// keeps its best residual and the next step starts from its best configuration. `step` is scratch
// that callers may reuse across calls; with it and `result` reused, tracking allocates nothing.
void track_trajectory(IkSolver& solver, const std::vector<Eigen::Isometry3d>& targets,
                      const Eigen::Ref<const Eigen::VectorXd>& q0, TrajectoryIkResult& result,
                      IkResult& step, const TrackingOptions& options = {});

// The same, returning a fresh result (allocates).
TrajectoryIkResult track_trajectory(IkSolver& solver, const std::vector<Eigen::Isometry3d>& targets,
                                    const Eigen::Ref<const Eigen::VectorXd>& q0);

}  // namespace isoemp
