#pragma once

#include <optional>
#include <string>

#include "kinematics/robot_model.h"
#include "report/joint_trajectory.h"

namespace isoemp {

// `isoemp export`: a results folder's joint path in a robot stack's format.
enum class TrajectoryFormat { kRosYaml, kCsvRadians, kCsvDegrees };

// "ros-yaml", "csv-rad", "csv-deg"; throws Error naming --format otherwise.
TrajectoryFormat parse_trajectory_format(const std::string& name);

// The trajectory of a result's joint path with the chain's URDF joint names (a mimic joint
// on the chain by the joint it follows, whose value the chain carries).
JointTrajectory result_joint_trajectory(const RobotModel& model, const Eigen::MatrixXd& q,
                                        double dt);

// The file's text: ros_joint_trajectory_yaml, or `t` and one column per joint (radians or
// degrees; prismatic joints stay in metres).
std::string trajectory_text(const JointTrajectory& trajectory, TrajectoryFormat format);

// What export_trajectory wrote: the file, its samples and their rate [Hz].
struct TrajectoryExport {
  std::string written;  // the file
  int samples = 0;
  double rate = 0.0;  // [Hz] of the samples written
};
// Reads RESULT_DIR's scene.json (robot) and joints.csv, resamples to `rate` Hz when given,
// writes atomically to `out` (empty: RESULT_DIR/joint_trajectory.yaml, joints_rad.csv or
// joints_deg.csv, with _<rate>hz before the extension when resampled). Throws Error naming
// the file or option at fault.
TrajectoryExport export_trajectory(const std::string& dir, TrajectoryFormat format,
                                   std::optional<double> rate, const std::string& out = "");

}  // namespace isoemp
