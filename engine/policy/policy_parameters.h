#pragma once

#include <Eigen/Core>

#include "policy/location_transform.h"

namespace isoemp {

// theta = {theta_L, theta_S}: where the demonstration sits (6) and its shape weights (N x 3).
struct PolicyParameters {
  LocationParameters theta_L = LocationParameters::Zero();
  Eigen::MatrixXd theta_S;
};

}  // namespace isoemp
