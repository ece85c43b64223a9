#pragma once

#include <string>

#include <Eigen/Core>

#include "kinematics/robot_model.h"

namespace isoemp {

// A timed joint path from anywhere, as `isoemp retime --joints` takes it: times t [s] and
// q (rows x dof) in the chain's joint order.
struct TimedJointPath {
  Eigen::VectorXd t;
  Eigen::MatrixXd q;
  // The path at even steps: the samples themselves when t is evenly spaced (to 1e-9 s),
  // else linear interpolation at the mean step. Sets dt.
  Eigen::MatrixXd uniform(double& dt) const;
};

// Reads a CSV whose header is `t` then one column per joint of the chain (any order, each
// once; joints.csv of a result is one): one row per sample, t increasing. Throws Error naming
// the file, the line and the column at fault (`source` names the text in messages).
TimedJointPath parse_joint_path_csv(const std::string& text, const std::string& source,
                                    const RobotModel& model);
// The same from the file at `path`.
TimedJointPath read_joint_path_csv(const std::string& path, const RobotModel& model);

}  // namespace isoemp
