// Forward kinematics of the installed planar arm through the installed engine.
#include <cstdio>

#include "common/error.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/robot_model.h"

int main() {
  try {
    const isoemp::RobotModel model =
        isoemp::RobotModel::from_urdf_file(std::string(ASSETS) + "/robots/planar3r.urdf");
    const Eigen::Isometry3d tip = isoemp::end_pose(model, Eigen::VectorXd::Zero(model.dof()));
    std::printf("consumer: %d joints, tip at %.3f %.3f %.3f\n", model.dof(), tip.translation().x(),
                tip.translation().y(), tip.translation().z());
  } catch (const isoemp::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
  return 0;
}
