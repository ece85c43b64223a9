#pragma once

#include <string>

#include "report/joint_trajectory.h"

namespace isoemp {

// A trajectory_msgs/msg/JointTrajectory in the YAML `ros2 topic echo` prints (header with a
// zero stamp and an empty frame_id, joint_names, points with positions, velocities,
// accelerations, an empty effort and time_from_start {sec, nanosec}), without echo's
// trailing `---`, so that `ros2 topic pub ... "$(cat joint_trajectory.yaml)"` loads it.
// Floats are written as Python's repr writes them (shortest round trip, always with a point).
std::string ros_joint_trajectory_yaml(const JointTrajectory& trajectory);

// A float as ROS's YAML prints it: "0.0", "1.5", "1.0e-05", ".inf", ".nan".
std::string yaml_float(double v);

}  // namespace isoemp
