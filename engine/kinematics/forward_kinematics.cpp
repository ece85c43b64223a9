#include "kinematics/forward_kinematics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

#include "common/cpu_dispatch.h"
#include "kinematics/fast_sincos.h"

namespace isoemp {
namespace {

// The angle of joint i's rotation: about its principal axis's positive direction when it
// has one (axis[k] is +1 or -1), else about its axis; multiplier: a mimic joint's, else 1.
double joint_angle(const Joint& joint, double q) {
  const int k = joint.principal_axis;
  return joint.multiplier * q * (k >= 0 ? joint.axis[k] : 1.0);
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

// The joint's axis in the base frame, and R times the joint's rotation by (s, c) about its
// principal axis K: only columns (K + 1) % 3 and (K + 2) % 3 change.
template <int K>
inline void turn_about(const Joint& joint, double s, double c, Eigen::Matrix3d& R,
                       Eigen::Vector3d& axis) {
  constexpr int a = (K + 1) % 3;
  constexpr int b = (K + 2) % 3;
  axis = joint.axis[K] * R.col(K);
  const Eigen::Vector3d r_a = R.col(a);
  const Eigen::Vector3d r_b = R.col(b);
  R.col(a) = c * r_a + s * r_b;
  R.col(b) = c * r_b - s * r_a;
}

// turn_about for the joint's principal axis, by cases: fixed column indices keep R in
// registers along the chain (with the batched sines: 141 -> 81 ns per LWR 4+ pass).
inline void turn_about_principal_axis(const Joint& joint, double s, double c, Eigen::Matrix3d& R,
                                      Eigen::Vector3d& axis) {
  switch (joint.principal_axis) {
    case 0:
      turn_about<0>(joint, s, c, R, axis);
      break;
    case 1:
      turn_about<1>(joint, s, c, R, axis);
      break;
    default:
      turn_about<2>(joint, s, c, R, axis);
      break;
  }
}

// p += R t, skipping the terms that are exact zeros (every LWR 4+ origin: 15 flops -> 6).
// The column by cases, as in turn_about_principal_axis: R.col(k) with k known only at run
// time kept R on the stack, and each joint's p waited for a load of it.
inline void add_rotated(const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                        const FixedTransformShortcuts& shortcuts, Eigen::Vector3d& p) {
  switch (shortcuts.translation_axis) {
    case 0:
      p += R.col(0) * t[0];
      break;
    case 1:
      p += R.col(1) * t[1];
      break;
    case 2:
      p += R.col(2) * t[2];
      break;
    default:
      p += R * t;
      break;
  }
}

}  // namespace

// With AVX2 the batched sines take two vector passes instead of four: 80 -> 62 ns per LWR 4+
// pass on a Zen 5 core, bit-identical.
ISOEMP_AVX2_CLONE
void forward_kinematics(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        KinematicsWorkspace& ws) {
  assert(q.size() == model.dof());
  assert(static_cast<int>(ws.joint_frames.size()) == model.dof());
  // Rotation and translation composed by hand: Eigen's Isometry3d product multiplies 4x4.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  // Sizes and data pointers in locals: Eigen's vector stores may alias anything, so reads
  // through the vectors would be redone (a division for size()) after every store.
  const int n = model.dof();
  const Joint* const joints = model.joints().data();
  const double* const qi = q.data();
  Eigen::Isometry3d* const frames = ws.joint_frames.data();
  Eigen::Vector3d* const axes = ws.axes.data();
  // Every joint's sine and cosine first: they depend on q alone, so they run side by side
  // instead of waiting, joint by joint, for the chain of rotations. The angles are assembled
  // in registers and stored four at a time, as the batch loads them: its vector loads could
  // not be forwarded from eight single stores and would wait for the cache (3 % of a
  // golf_lwr4 run).
  static_assert(kSincosBatch == 8, "two stores of four angles");
  typedef double FourAngles __attribute__((vector_size(32)));
  const int batched = std::min(n, kSincosBatch);
  const auto angle = [&](int i) { return i < batched ? joint_angle(joints[i], qi[i]) : 0.0; };
  const FourAngles low = {angle(0), angle(1), angle(2), angle(3)};
  const FourAngles high = {angle(4), angle(5), angle(6), angle(7)};
  double angles[kSincosBatch], sines[kSincosBatch], cosines[kSincosBatch];
  std::memcpy(angles, &low, sizeof low);
  std::memcpy(angles + 4, &high, sizeof high);
  fast_sincos_batch(angles, sines, cosines);
  for (int i = 0; i < n; ++i) {
    const Joint& joint = joints[i];
    add_rotated(R, joint.origin.translation(), joint.origin_shortcuts, p);
    double s, c;
    if (i < batched) {
      s = sines[i];
      c = cosines[i];
    } else {
      fast_sincos(joint_angle(joint, qi[i]), s, c);
    }
    if (!joint.origin_shortcuts.is_translation) R = (R * joint.origin.linear()).eval();
    const int k = joint.principal_axis;
    if (joint.is_revolute()) {
      if (k >= 0) {
        turn_about_principal_axis(joint, s, c, R, axes[i]);  // every shipped arm
      } else {
        axes[i].noalias() = R * joint.axis;
        R = (R * axis_rotation(joint.axis, s, c)).eval();
      }
    } else {
      if (k >= 0) {
        axes[i] = joint.axis[k] * R.col(k);
      } else {
        axes[i].noalias() = R * joint.axis;
      }
      p += axes[i] * (joint.multiplier * qi[i]);  // a mimic joint's multiplier, else 1
    }
    frames[i].linear() = R;
    frames[i].translation() = p;
  }
  const Eigen::Isometry3d& end = model.end_offset();
  const FixedTransformShortcuts& end_shortcuts = model.end_offset_shortcuts();
  if (end_shortcuts.is_translation) {
    ws.end.linear() = R;
  } else {
    ws.end.linear().noalias() = R * end.linear();
  }
  add_rotated(R, end.translation(), end_shortcuts, p);
  ws.end.translation() = p;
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
