#include "policy/location_transform.h"

#include <cmath>

namespace isoemp {

Eigen::Isometry3d location_to_transform(const LocationParameters& theta_L) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = theta_L.head<3>();
  T.linear() = (Eigen::AngleAxisd(theta_L[5], Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(theta_L[4], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(theta_L[3], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

LocationParameters transform_to_location(const Eigen::Isometry3d& T_WD) {
  const Eigen::Matrix3d& R = T_WD.linear();
  LocationParameters theta;
  theta.head<3>() = T_WD.translation();
  theta[4] = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));  // pitch
  theta[3] = std::atan2(R(2, 1), R(2, 2));                        // roll
  theta[5] = std::atan2(R(1, 0), R(0, 0));                        // yaw
  return theta;
}

const std::array<const char*, 6>& location_component_names() {
  static const std::array<const char*, 6> names{"x", "y", "z", "roll", "pitch", "yaw"};
  return names;
}

int location_component(const std::string& name) {
  const auto& names = location_component_names();
  for (int i = 0; i < 6; ++i) {
    if (name == names[i]) return i;
  }
  return -1;
}

}  // namespace isoemp
