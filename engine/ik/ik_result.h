#pragma once

#include <Eigen/Core>

namespace isoemp {

// One IK solve's answer: the best configuration, its residual and the work it took.
struct IkResult {
  Eigen::VectorXd q;        // the best configuration found (within the joint limits)
  Eigen::VectorXd error;    // target - reached: position (3) [, rotation vector (3)], unweighted
  double error_norm = 0.0;  // the weighted norm that the solver minimized (see IkOptions)
  int iterations = 0;       // over all attempts
  int restarts = 0;         // random restarts used
  bool converged = false;
};

}  // namespace isoemp
