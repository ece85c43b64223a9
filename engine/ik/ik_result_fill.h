#pragma once

#include <Eigen/Geometry>

#include "ik/ik_options.h"
#include "ik/ik_result.h"
#include "kinematics/kinematics_workspace.h"
#include "kinematics/robot_model.h"

namespace isoemp {

// Writes q, the unweighted error vector, the weighted norm and `converged` for configuration
// q, so that every solver reports its residual the same way. Uses ws as scratch.
void fill_ik_result(const RobotModel& model, const IkOptions& options,
                    const Eigen::Isometry3d& target, const Eigen::VectorXd& q,
                    KinematicsWorkspace& ws, IkResult& result);
// The same when the caller already knows the end frame `reached` at q.
void fill_ik_result(const IkOptions& options, const Eigen::Isometry3d& target,
                    const Eigen::VectorXd& q, const Eigen::Isometry3d& reached, IkResult& result);

}  // namespace isoemp
