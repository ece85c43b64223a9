#include "dynamics/joint_limits.h"

#include <cmath>
#include <limits>

#include "common/error.h"

namespace isoemp {
namespace {

// A per-joint list of the scene: empty (the robot's rule), one value for every joint, or one
// per joint.
void check_per_joint(const std::vector<double>& values, int n, const std::string& field) {
  const int given = static_cast<int>(values.size());
  if (given != 0 && given != 1 && given != n) {
    throw Error(field + ": expected one number or " + std::to_string(n) + " (one per joint), got " +
                std::to_string(given));
  }
}

}  // namespace

JointLimits joint_limits(const RobotModel& model, const LimitSettings& s,
                         const std::string& where) {
  const int n = model.dof();
  // The scene's values are checked whether or not the block is enabled: a disabled block
  // keeps them, to be enabled later.
  check_per_joint(s.acceleration, n, where + ".acceleration");
  check_per_joint(s.jerk, n, where + ".jerk");
  JointLimits limits;
  if (!s.enabled) return limits;
  if (!s.jerk.empty()) {
    limits.jerk.resize(n);
    for (int i = 0; i < n; ++i) {
      limits.jerk[i] = s.jerk.size() == 1 ? s.jerk[0] : s.jerk[i];
      if (!(limits.jerk[i] > 0.0) || !std::isfinite(limits.jerk[i]))
        throw Error(where + ".jerk: expected numbers > 0");
    }
  }
  limits.velocity.resize(n);
  limits.acceleration.resize(n);
  limits.effort.resize(n);
  for (int i = 0; i < n; ++i) {
    const Joint& j = model.joints()[i];
    const std::string joint = model.source() + ": joint '" + j.name + "': <limit ";
    if (!(j.velocity > 0.0))
      throw Error(joint + "velocity>: expected > 0 (or set limits.enabled false)");
    if (!(j.effort > 0.0))
      throw Error(joint + "effort>: expected > 0 (or set limits.enabled false)");
    limits.velocity[i] = s.velocity_scale * j.velocity;
    limits.effort[i] = s.effort_scale * j.effort;
    if (s.acceleration_none) {
      limits.acceleration[i] = std::numeric_limits<double>::infinity();
      continue;
    }
    if (s.acceleration.empty()) {
      limits.acceleration[i] = j.acceleration;
    } else {
      limits.acceleration[i] = s.acceleration.size() == 1 ? s.acceleration[0] : s.acceleration[i];
    }
    if (!(limits.acceleration[i] > 0.0) || !std::isfinite(limits.acceleration[i])) {
      throw Error(where + ".acceleration: expected numbers > 0");
    }
  }
  return limits;
}

}  // namespace isoemp
