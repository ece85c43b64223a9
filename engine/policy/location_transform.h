#pragma once

#include <array>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace isoemp {

// theta_L = (x, y, z, roll, pitch, yaw) <-> T_WD, which maps frame D (the demonstration's)
// into W (the robot's): T_WD = Trans(x, y, z) * Rz(yaw) * Ry(pitch) * Rx(roll), the URDF rpy
// convention. Roll-pitch-yaw makes "yaw locked" (the paper's real-robot experiment) a single
// component; the search never comes near pitch = +-90 deg from a sensible start.
using LocationParameters = Eigen::Matrix<double, 6, 1>;

// T_WD of theta_L = (x, y, z [m], roll, pitch, yaw [rad]).
Eigen::Isometry3d location_to_transform(const LocationParameters& theta_L);
// theta_L of T_WD (the inverse of location_to_transform).
LocationParameters transform_to_location(const Eigen::Isometry3d& T_WD);

// "x", "y", "z", "roll", "pitch", "yaw" -> 0..5; -1 for anything else.
int location_component(const std::string& name);
// The six components' names in order: x, y, z, roll, pitch, yaw.
const std::array<const char*, 6>& location_component_names();

}  // namespace isoemp
