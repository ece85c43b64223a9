#pragma once

#include <string>

#include "optim/problem.h"
#include "optim/snapshot.h"

namespace isoemp {

// Reads a results folder written by write_results back as the delivered Snapshot (T_WD, theta_L,
// X_W, X_D, q, e, its cost) for the problem it came from. Throws Error naming the file and
// line when a file is missing, truncated or does not fit the problem (sample or joint count).
Snapshot read_results(const std::string& dir, const Problem& problem);

// A results folder's joints.csv: times and the joint path (T x dof). Throws Error naming the
// file and line when it is missing, short of two samples, of another joint count or unevenly
// timed.
struct JointPath {
  Eigen::VectorXd t;
  Eigen::MatrixXd q;
  double dt = 0.0;
};
// Reads joints.csv at `path` for a robot of `dof` joints (see JointPath).
JointPath read_joint_path(const std::string& path, int dof);

}  // namespace isoemp
