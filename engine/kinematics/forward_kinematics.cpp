#include "kinematics/forward_kinematics.h"

#include <cassert>
#include <cmath>

namespace isoemp {
namespace {

// Rotation by angle about a unit axis (Rodrigues).
Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& a, double angle) {
  const double s = std::sin(angle);
  const double c = std::cos(angle);
  const double v = 1.0 - c;
  Eigen::Matrix3d r;
  r << c + a.x() * a.x() * v, a.x() * a.y() * v - a.z() * s, a.x() * a.z() * v + a.y() * s,
      a.y() * a.x() * v + a.z() * s, c + a.y() * a.y() * v, a.y() * a.z() * v - a.x() * s,
      a.z() * a.x() * v - a.y() * s, a.z() * a.y() * v + a.x() * s, c + a.z() * a.z() * v;
  return r;
}

}  // namespace

void forward_kinematics(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        KinematicsWorkspace& ws) {
  assert(q.size() == model.dof());
  assert(static_cast<int>(ws.joint_frames.size()) == model.dof());
  const auto& joints = model.joints();
  Eigen::Isometry3d parent = Eigen::Isometry3d::Identity();
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = joints[i];
    const Eigen::Isometry3d at_joint = parent * joint.origin;
    Eigen::Isometry3d& frame = ws.joint_frames[i];
    ws.axes[i].noalias() = at_joint.linear() * joint.axis;
    if (joint.is_revolute()) {
      frame.linear().noalias() = at_joint.linear() * axis_rotation(joint.axis, q[i]);
      frame.translation() = at_joint.translation();
    } else {
      frame.linear() = at_joint.linear();
      frame.translation() = at_joint.translation() + ws.axes[i] * q[i];
    }
    parent = frame;
  }
  ws.end = parent * model.end_offset();
}

Eigen::Isometry3d link_pose(const KinematicsWorkspace& ws, const ChainLink& link) {
  if (link.joint < 0) return link.offset;
  return ws.joint_frames[link.joint] * link.offset;
}

Eigen::Isometry3d end_pose(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  KinematicsWorkspace ws(model);
  forward_kinematics(model, q, ws);
  return ws.end;
}

}  // namespace isoemp
