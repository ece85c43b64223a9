#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace isoemp {

// A timed joint path as a robot stack takes it (trajectory_msgs/JointTrajectory's points):
// per sample the time from the start, positions, velocities and accelerations. The rates
// are joint_velocities / joint_accelerations of the positions at the step dt, the same
// finite differences the limits term, the verdict and the replay use.
struct JointTrajectory {
  std::vector<std::string> joint_names;
  std::vector<bool> revolute;  // per joint: radians (true) or metres
  double dt = 0.0;             // the sample step [s]
  Eigen::VectorXd time_from_start;
  Eigen::MatrixXd positions;  // T x dof
  Eigen::MatrixXd velocities;
  Eigen::MatrixXd accelerations;
};

// The trajectory of a sampled path q (T x dof, step dt, T >= 2).
JointTrajectory make_joint_trajectory(std::vector<std::string> joint_names,
                                      std::vector<bool> revolute, const Eigen::MatrixXd& q,
                                      double dt);

// The same motion at `rate` Hz: positions from the cubic Hermite of the samples and their
// velocities (the replay's reference), at k / rate for k = 0, 1, ...; the first sample is
// the first position and the last the end position, held until the first tick at or after
// the end (so the step stays exactly 1 / rate). Throws Error unless rate > 0.
JointTrajectory resample_joint_trajectory(const JointTrajectory& trajectory, double rate);

}  // namespace isoemp
