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

OrbitCamera OrbitCamera::fitting(const std::vector<Eigen::Vector3d>& points, double aspect,
                                 double azimuth, double elevation, double fill) {
  OrbitCamera camera;
  camera.azimuth = azimuth;
  camera.elevation = elevation;
  if (points.empty()) return camera;
  Eigen::AlignedBox3d box;
  for (const auto& p : points) box.extend(p);
  camera.target = box.center();
  const double ty = std::tan(0.5 * camera.fov_y) * fill, tx = ty * aspect;
  const Eigen::Vector3d back = (camera.eye() - camera.target).normalized();  // eye direction
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(back.dot(up)) > 0.999) up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d side = (-back).cross(up).normalized(), above = side.cross(-back);
  // Perspective shifts the picture's centre with the distance: alternate the distance that
  // fits every point and a target that centres their projected extent; a few rounds settle.
  const auto fit_distance = [&] {
    double distance = 0.05;
    for (const auto& p : points) {
      const Eigen::Vector3d r = p - camera.target;
      const double toward = r.dot(back);  // nearer the eye: needs more distance
      distance = std::max(
          distance, toward + std::max(std::abs(r.dot(side)) / tx, std::abs(r.dot(above)) / ty));
    }
    camera.distance = distance;
  };
  for (int round = 0; round < 6; ++round) {
    fit_distance();
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : points) {
      const Eigen::Vector3d r = p - camera.target;
      const double depth = camera.distance - r.dot(back);
      x0 = std::min(x0, r.dot(side) / depth);
      x1 = std::max(x1, r.dot(side) / depth);
      y0 = std::min(y0, r.dot(above) / depth);
      y1 = std::max(y1, r.dot(above) / depth);
    }
    // Move the target in the view plane (at the target's depth) onto the picture's centre.
    camera.target += camera.distance * (0.5 * (x0 + x1) * side + 0.5 * (y0 + y1) * above);
  }
  fit_distance();
  return camera;
}

}  // namespace isoemp
