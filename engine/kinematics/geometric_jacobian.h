#pragma once

#include <Eigen/Core>

#include "kinematics/kinematics_workspace.h"
#include "kinematics/robot_model.h"

namespace isoemp {

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// The geometric Jacobian (6 x dof) of the end frame's origin, in the base frame: rows 0-2 map
// joint velocities to linear velocity, rows 3-5 to angular velocity. Analytic; call after
// forward_kinematics with the same configuration. Allocation-free when J is sized.
void geometric_jacobian(const RobotModel& model, const KinematicsWorkspace& ws, Jacobian& J);

}  // namespace isoemp
