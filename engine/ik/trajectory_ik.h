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
  // Only when asked for (TrackingOptions::keep_frames): joint i's frame at q_t, as
  // forward_kinematics leaves it in KinematicsWorkspace::joint_frames, at [t * dof + i].
  std::vector<Eigen::Isometry3d> joint_frames;
};

struct TrackingOptions {
  // Seed step t (t >= 3) from the last answer plus the part of the last joint step that moved
  // the task, q_{t-1} + J^+ J (q_{t-1} - q_{t-2}) with J at q_{t-1}, when both converged and
  // the solver shares its kinematics (else from the last answer). Plain 2 q_{t-1} - q_{t-2}
  // would carry a redundant arm's null-space motion on from step to step and drift it into
  // its limits. Off by default: on golf_lwr4 it saves 12 % of the LM iterations but costs a
  // forward kinematics pass per step at the new seed, 8 % more work in all.
  bool extrapolate = false;
  // Keep every step's joint frames (from the solver's own last kinematics where it holds
  // them), for costs that place the links.
  bool keep_frames = false;
};

// Solves each target in turn, warm-started from the previous step's answer (q0 for the
// first; see TrackingOptions). A step that cannot be reached keeps its best residual and the
// next step starts from its best configuration. `step` is scratch that callers may reuse
// across calls; with it and `result` reused, tracking allocates nothing.
void track_trajectory(IkSolver& solver, const std::vector<Eigen::Isometry3d>& targets,
                      const Eigen::Ref<const Eigen::VectorXd>& q0, TrajectoryIkResult& result,
                      IkResult& step, const TrackingOptions& options = {});

TrajectoryIkResult track_trajectory(IkSolver& solver, const std::vector<Eigen::Isometry3d>& targets,
                                    const Eigen::Ref<const Eigen::VectorXd>& q0);

}  // namespace isoemp
