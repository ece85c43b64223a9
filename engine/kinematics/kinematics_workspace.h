#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "kinematics/robot_model.h"

namespace isoemp {

// Scratch space for forward kinematics of one RobotModel (Pinocchio's Model/Data split):
// allocated once, then reused so that the hot path never allocates.
struct KinematicsWorkspace {
  explicit KinematicsWorkspace(const RobotModel& model)
      : joint_frames(model.dof(), Eigen::Isometry3d::Identity()) {}

  // Frame of joint i's child link in the base frame, after the joint's motion.
  std::vector<Eigen::Isometry3d> joint_frames;
  // Unit joint axes in the base frame.
  std::vector<Eigen::Vector3d> axes = std::vector<Eigen::Vector3d>(joint_frames.size());
  // The end frame (tip link, then tool) in the base frame.
  Eigen::Isometry3d end = Eigen::Isometry3d::Identity();
};

}  // namespace isoemp
