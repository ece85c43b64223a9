#include "ik/ik_result_fill.h"

#include "ik/pose_error.h"
#include "kinematics/forward_kinematics.h"

namespace isoemp {

void fill_ik_result(const RobotModel& model, const IkOptions& options,
                    const Eigen::Isometry3d& target, const Eigen::VectorXd& q,
                    KinematicsWorkspace& ws, IkResult& result) {
  forward_kinematics(model, q, ws);
  fill_ik_result(options, target, q, ws.end, result);
}

void fill_ik_result(const IkOptions& options, const Eigen::Isometry3d& target,
                    const Eigen::VectorXd& q, const Eigen::Isometry3d& reached, IkResult& result) {
  result.q = q;
  if (options.mode == IkMode::kPose) {
    result.error = weighted_pose_error<6>(target, reached, 1.0);
    result.error_norm = std::sqrt(result.error.head<3>().squaredNorm() +
                                  options.orientation_weight * options.orientation_weight *
                                      result.error.tail<3>().squaredNorm());
  } else {
    result.error = weighted_pose_error<3>(target, reached, 1.0);
    result.error_norm = result.error.norm();
  }
  result.converged = result.error_norm < options.tolerance;
}

}  // namespace isoemp
