#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kinematics/kinematics_workspace.h"
#include "kinematics/robot_model.h"

namespace isoemp {

// Fills ws.joint_frames, ws.axes and ws.end for configuration q (size model.dof()).
// Allocation-free.
void forward_kinematics(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        KinematicsWorkspace& ws);

// Pose of ChainLink `link` in the base frame, after forward_kinematics.
Eigen::Isometry3d link_pose(const KinematicsWorkspace& ws, const ChainLink& link);

// Convenience for callers off the hot path: the end frame (tip + tool) in the base frame.
Eigen::Isometry3d end_pose(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace isoemp
