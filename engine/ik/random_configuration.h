#pragma once

#include <cmath>
#include <random>

#include <Eigen/Core>

#include "kinematics/robot_model.h"

namespace isoemp {

// A configuration drawn uniformly within the joint limits ([-pi, pi] for continuous joints).
template <class Rng>
void random_configuration(const RobotModel& model, Rng& rng, Eigen::Ref<Eigen::VectorXd> q) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joints()[i];
    const double lo = j.has_limits() ? j.lower : -M_PI;
    const double hi = j.has_limits() ? j.upper : M_PI;
    q[i] = lo + (hi - lo) * unit(rng);
  }
}

}  // namespace isoemp
