#include "kinematics/geometric_jacobian.h"

namespace isoemp {

void geometric_jacobian(const RobotModel& model, const KinematicsWorkspace& ws, Jacobian& J) {
  J.resize(6, model.dof());
  const Eigen::Vector3d p_end = ws.end.translation();
  for (int i = 0; i < model.dof(); ++i) {
    const Eigen::Vector3d& z = ws.axes[i];
    if (model.joints()[i].is_revolute()) {
      J.col(i).head<3>() = z.cross(p_end - ws.joint_frames[i].translation());
      J.col(i).tail<3>() = z;
    } else {
      J.col(i).head<3>() = z;
      J.col(i).tail<3>().setZero();
    }
    if (model.joints()[i].multiplier != 1.0) J.col(i) *= model.joints()[i].multiplier;  // mimic
  }
}

}  // namespace isoemp
