// libFuzzer target: RobotModel from URDF text (urdfdom, tinyxml), then one FK evaluation.
#include <string>

#include "common/error.h"
#include "fuzz_support.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/robot_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const isoemp::RobotModel robot = isoemp::RobotModel::from_urdf_string(xml, "fuzz.urdf");
    isoemp::KinematicsWorkspace workspace(robot);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.dof());
    robot.clamp(q);
    isoemp::forward_kinematics(robot, q, workspace);
  } catch (const isoemp::Error&) {
  }
  return 0;
}
