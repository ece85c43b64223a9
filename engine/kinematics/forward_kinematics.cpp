#include "kinematics/forward_kinematics.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "kinematics/fast_sincos.h"

namespace isoemp {
namespace {

// Sine and cosine of joint i's rotation: about its principal axis's positive direction when
// it has one (axis[k] is +1 or -1), else about its axis; multiplier: a mimic joint's, else 1.
void joint_sincos(const Joint& joint, double q, double& s, double& c) {
  const int k = joint.principal_axis;
  fast_sincos(joint.multiplier * q * (k >= 0 ? joint.axis[k] : 1.0), s, c);
}

// Rotation by the angle whose sine and cosine are s, c about a unit axis (Rodrigues).
Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& a, double s, double c) {
  const double v = 1.0 - c;
  Eigen::Matrix3d r;
  r << c + a.x() * a.x() * v, a.x() * a.y() * v - a.z() * s, a.x() * a.z() * v + a.y() * s,
      a.y() * a.x() * v + a.z() * s, c + a.y() * a.y() * v, a.y() * a.z() * v - a.x() * s,
      a.z() * a.x() * v - a.y() * s, a.z() * a.y() * v + a.x() * s, c + a.z() * a.z() * v;
  return r;
}

// R * the joint's rotation (s, c from joint_sincos), exploiting a principal axis: only two
// columns of R change.
void rotate_about_joint_axis(const Joint& joint, double s, double c, const Eigen::Matrix3d& R,
                             Eigen::Matrix3d& out) {
  const int k = joint.principal_axis;
  if (k < 0) {
    out.noalias() = R * axis_rotation(joint.axis, s, c);
    return;
  }
  const int a = (k + 1) % 3;
  const int b = (k + 2) % 3;
  out.col(k) = R.col(k);
  out.col(a) = c * R.col(a) + s * R.col(b);
  out.col(b) = c * R.col(b) - s * R.col(a);
}

}  // namespace

void forward_kinematics(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        KinematicsWorkspace& ws) {
  assert(q.size() == model.dof());
  assert(static_cast<int>(ws.joint_frames.size()) == model.dof());
  // Rotation and translation composed by hand: Eigen's Isometry3d product multiplies 4x4.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const auto& joints = model.joints();
  // Every joint's sine and cosine first: they depend on q alone, so they run side by side
  // instead of waiting, joint by joint, for the chain of rotations.
  constexpr int kBatch = 16;
  double sines[kBatch], cosines[kBatch];
  const int batched = std::min(model.dof(), kBatch);
  for (int i = 0; i < batched; ++i) joint_sincos(joints[i], q[i], sines[i], cosines[i]);
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& joint = joints[i];
    p += R * joint.origin.translation();
    double s, c;
    if (i < batched) {
      s = sines[i];
      c = cosines[i];
    } else {
      joint_sincos(joint, q[i], s, c);
    }
    const int k = joint.principal_axis;
    if (joint.origin_is_translation && k >= 0 && joint.is_revolute()) {
      // The common case (every shipped arm): rotate two columns of R in place.
      ws.axes[i] = joint.axis[k] * R.col(k);
      const int a = (k + 1) % 3;
      const int b = (k + 2) % 3;
      const Eigen::Vector3d r_a = R.col(a);
      const Eigen::Vector3d r_b = R.col(b);
      R.col(a) = c * r_a + s * r_b;
      R.col(b) = c * r_b - s * r_a;
      ws.joint_frames[i].linear() = R;
      ws.joint_frames[i].translation() = p;
      continue;
    }
    Eigen::Matrix3d R_joint;
    if (joint.origin_is_translation) {
      R_joint = R;
    } else {
      R_joint.noalias() = R * joint.origin.linear();
    }
    if (joint.principal_axis >= 0) {
      ws.axes[i] = joint.axis[joint.principal_axis] * R_joint.col(joint.principal_axis);
    } else {
      ws.axes[i].noalias() = R_joint * joint.axis;
    }
    if (joint.is_revolute()) {
      rotate_about_joint_axis(joint, s, c, R_joint, R);
    } else {
      R = R_joint;
      p += ws.axes[i] * (joint.multiplier * q[i]);  // a mimic joint's multiplier, else 1
    }
    ws.joint_frames[i].linear() = R;
    ws.joint_frames[i].translation() = p;
  }
  const Eigen::Isometry3d& end = model.end_offset();
  ws.end.linear().noalias() = R * end.linear();
  ws.end.translation() = p + R * end.translation();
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
