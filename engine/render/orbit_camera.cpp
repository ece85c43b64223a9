#include "render/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace isoemp {

Eigen::Vector3d OrbitCamera::eye() const {
  return target + distance * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                             std::cos(elevation) * std::sin(azimuth),
                                             std::sin(elevation));
}

Eigen::Matrix4f OrbitCamera::view() const {
  const Eigen::Vector3d f = (target - eye()).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(f.dot(up)) > 0.999) up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye());
  m(1, 3) = -u.dot(eye());
  m(2, 3) = f.dot(eye());
  return m.cast<float>();
}

Eigen::Matrix4f OrbitCamera::projection(double aspect) const {
  const double near_plane = std::max(0.01, distance * 0.01);
  const double far_plane = distance * 10.0 + 10.0;
  const double t = 1.0 / std::tan(0.5 * fov_y);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  p(2, 3) = 2.0 * far_plane * near_plane / (near_plane - far_plane);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

OrbitCamera OrbitCamera::framing(const Eigen::AlignedBox3d& box, double aspect, double azimuth,
                                 double elevation) {
  OrbitCamera camera;
  camera.azimuth = azimuth;
  camera.elevation = elevation;
  camera.target = box.center();
  const double radius = std::max(0.5 * box.diagonal().norm(), 0.05);
  const double half_fov =
      0.5 * std::min(camera.fov_y, 2.0 * std::atan(std::tan(0.5 * camera.fov_y) * aspect));
  camera.distance = 1.02 * radius / std::sin(half_fov);  // the bounding sphere in view
  return camera;
}

}  // namespace isoemp
