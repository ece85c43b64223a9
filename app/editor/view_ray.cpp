#include "view_ray.h"

#include <cmath>

namespace isoemp::editor {

Ray pixel_ray(const OrbitCamera& camera, double x, double y, int width, int height) {
  // The inverse of OrbitCamera::view() and projection(), through the pixel's centre.
  const Eigen::Matrix4d view = camera.view().cast<double>();
  const Eigen::Vector3d right = view.block<1, 3>(0, 0).transpose();
  const Eigen::Vector3d up = view.block<1, 3>(1, 0).transpose();
  const Eigen::Vector3d forward = -view.block<1, 3>(2, 0).transpose();
  const double t = std::tan(0.5 * camera.fov_y);
  const double aspect = static_cast<double>(width) / height;
  const double nx = 2.0 * (x + 0.5) / width - 1.0;
  const double ny = 1.0 - 2.0 * (y + 0.5) / height;
  return {camera.eye(), (forward + right * nx * t * aspect + up * ny * t).normalized()};
}

std::optional<Eigen::Vector2d> project(const OrbitCamera& camera, const Eigen::Vector3d& point,
                                       int width, int height) {
  const Eigen::Vector4d clip =
      (camera.projection(static_cast<double>(width) / height).cast<double>() *
       camera.view().cast<double>() * point.homogeneous());
  if (clip.w() <= 1e-9) return std::nullopt;
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  return Eigen::Vector2d((ndc.x() + 1.0) * 0.5 * width - 0.5, (1.0 - ndc.y()) * 0.5 * height - 0.5);
}

std::optional<Eigen::Vector3d> intersect_plane(const Ray& ray, const Eigen::Vector3d& point,
                                               const Eigen::Vector3d& normal) {
  const double d = ray.direction.dot(normal);
  if (std::abs(d) < 1e-9) return std::nullopt;
  const double s = (point - ray.origin).dot(normal) / d;
  if (s < 0) return std::nullopt;
  return ray.origin + s * ray.direction;
}

std::optional<double> closest_on_axis(const Ray& ray, const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& axis) {
  // Closest points of two lines: origin + s axis and ray.origin + r ray.direction.
  const Eigen::Vector3d w = origin - ray.origin;
  const double b = axis.dot(ray.direction);
  const double denominator = 1.0 - b * b;
  if (denominator < 1e-9) return std::nullopt;
  return (b * ray.direction.dot(w) - axis.dot(w)) / denominator;
}

}  // namespace isoemp::editor
