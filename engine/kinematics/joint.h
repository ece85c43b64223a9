#pragma once

#include <cmath>
#include <string>

#include <Eigen/Geometry>

namespace isoemp {

enum class JointType { kRevolute, kContinuous, kPrismatic };

// What forward kinematics may skip when it applies a fixed transform, derived at load: the
// rotation when there is none; R t's zero terms when the translation lies on x, y or z
// (translation_axis 0, 1, 2; -1 otherwise). The terms skipped are exact zeros: same bits.
struct FixedTransformShortcuts {
  bool is_translation = false;
  int translation_axis = -1;
};

// The shortcuts a fixed transform allows (exact zeros only).
inline FixedTransformShortcuts shortcuts_of(const Eigen::Isometry3d& transform) {
  FixedTransformShortcuts shortcuts;
  shortcuts.is_translation = transform.linear().isIdentity(0.0);
  const Eigen::Vector3d& t = transform.translation();
  for (int k = 0; k < 3; ++k) {
    if (t[(k + 1) % 3] == 0.0 && t[(k + 2) % 3] == 0.0 && std::isfinite(t[k])) {
      shortcuts.translation_axis = k;  // zero translation: z
    }
  }
  return shortcuts;
}

// One movable joint of a serial chain. `origin` places the joint frame in the frame of the
// previous movable joint's child link (fixed joints in between are folded into it).
struct Joint {
  std::string name;
  std::string child_link;
  JointType type = JointType::kRevolute;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the joint frame
  double lower = 0.0;  // position limits [rad or m]; -inf/+inf for continuous joints
  double upper = 0.0;
  double velocity = 0.0;  // velocity limit [rad/s or m/s]; 0 when the URDF gives none
  double effort = 0.0;    // effort limit [N m or N]; 0 when the URDF gives none
  // Acceleration limit [rad/s^2 or m/s^2]. URDF has no such attribute: the rule
  // kAccelerationPerVelocity * velocity (full speed in 0.2 s) unless a scene overrides it.
  double acceleration = 0.0;
  static constexpr double kAccelerationPerVelocity = 5.0;
  // A URDF <mimic> joint on the chain: it turns (or slides) by multiplier * q, q being the
  // value of joint `mimics` (off the chain), whose limits above are; the mimic offset is
  // folded into `origin`. Empty and 1 for an ordinary joint.
  std::string mimics;
  double multiplier = 1.0;
  // Derived at load, for fast forward kinematics: the origin's shortcuts; the axis is +-x,
  // +-y or +-z (principal_axis 0, 1, 2; -1 otherwise).
  FixedTransformShortcuts origin_shortcuts;
  int principal_axis = -1;

  bool is_revolute() const { return type != JointType::kPrismatic; }
  bool has_limits() const { return type != JointType::kContinuous; }
};

}  // namespace isoemp
