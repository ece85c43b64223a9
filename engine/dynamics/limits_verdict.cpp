#include "dynamics/limits_verdict.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "common/error.h"
#include "dynamics/inverse_dynamics.h"
#include "dynamics/joint_rates.h"

namespace isoemp {

LimitsVerdict limits_verdict(const RobotModel& model, const JointLimits& limits,
                             const Eigen::MatrixXd& q, double dt) {
  LimitsVerdict v;
  if (limits.empty() || q.rows() == 0) return v;
  const Eigen::MatrixXd qd = joint_velocities(q, dt);
  const Eigen::MatrixXd qdd = joint_accelerations(q, dt);
  v.velocity_ratio = qd.cwiseAbs().colwise().maxCoeff().transpose().cwiseQuotient(limits.velocity);
  v.acceleration_ratio =
      qdd.cwiseAbs().colwise().maxCoeff().transpose().cwiseQuotient(limits.acceleration);
  bool inertials = true;
  try {
    const InverseDynamics dynamics(model);
    const Eigen::MatrixXd tau = dynamics.torques(q, qd, qdd);
    v.torque_ratio = tau.cwiseAbs().colwise().maxCoeff().transpose().cwiseQuotient(limits.effort);
  } catch (const Error&) {
    inertials = false;  // judged on velocity and acceleration only
  }
  const auto consider = [&](const Eigen::VectorXd& ratio, const char* kind) {
    for (Eigen::Index j = 0; j < ratio.size(); ++j) {
      if (ratio[j] > v.worst_ratio) {
        v.worst_ratio = ratio[j];
        v.worst_joint = static_cast<int>(j);
        v.worst_kind = kind;
      }
    }
  };
  if (limits.jerk.size() == q.cols()) {
    v.jerk_ratio =
        joint_jerks(q, dt).cwiseAbs().colwise().maxCoeff().transpose().cwiseQuotient(limits.jerk);
    consider(v.jerk_ratio, "jerk");
  }
  consider(v.velocity_ratio, "velocity");
  consider(v.acceleration_ratio, "acceleration");
  if (inertials) consider(v.torque_ratio, "torque");
  v.executable = v.worst_ratio <= LimitsVerdict::kTolerance;
  return v;
}

double executable_time_scale(const RobotModel& model, const JointLimits& limits,
                             const Eigen::MatrixXd& q, double dt) {
  const auto ok = [&](double s) { return limits_verdict(model, limits, q, dt * s).executable; };
  double lo = 1.0 / 16.0, hi = 64.0;
  if (!ok(hi)) return std::numeric_limits<double>::infinity();
  if (ok(lo)) return lo;
  while (hi / lo > 1.001) {
    const double mid = std::sqrt(lo * hi);
    (ok(mid) ? hi : lo) = mid;
  }
  return hi;
}

std::string verdict_text(const RobotModel& model, const LimitsVerdict& v) {
  if (v.executable || v.worst_joint < 0) return "executable";
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.3gx", v.worst_ratio);
  return "exceeds limits: " + model.joints()[v.worst_joint].name + " " + v.worst_kind + " " + ratio;
}

}  // namespace isoemp
