#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace isoemp {

// A camera orbiting a target point, z up: azimuth about z from +x, elevation above the
// x-y plane (radians), distance in metres.
struct OrbitCamera {
  double azimuth = 0.6;
  double elevation = 0.45;
  double distance = 3.0;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double fov_y = 0.6;  // vertical field of view [rad]

  Eigen::Vector3d eye() const;
  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection(double aspect) const;

  // Keeps the direction, moves target and distance so that the box fills the view.
  static OrbitCamera framing(const Eigen::AlignedBox3d& box, double aspect, double azimuth = 0.6,
                             double elevation = 0.45);

  // Keeps the direction, moves target and distance so that the points' perspective picture
  // is centred and fills `fill` of the view's tighter side: a tight fit, unlike the box's
  // bounding sphere. No points: the default camera.
  static OrbitCamera fitting(const std::vector<Eigen::Vector3d>& points, double aspect,
                             double azimuth = 0.6, double elevation = 0.45, double fill = 0.9);
};

}  // namespace isoemp
