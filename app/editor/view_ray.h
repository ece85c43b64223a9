#pragma once

#include <optional>

#include <Eigen/Core>

#include "render/orbit_camera.h"

namespace isoemp::editor {

// Picking and dragging in the 3D view. Pixels count from the view's top-left corner.
struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // unit
};

Ray pixel_ray(const OrbitCamera& camera, double x, double y, int width, int height);
// Where a point appears, or nothing when it is behind the camera.
std::optional<Eigen::Vector2d> project(const OrbitCamera& camera, const Eigen::Vector3d& point,
                                       int width, int height);
std::optional<Eigen::Vector3d> intersect_plane(const Ray& ray, const Eigen::Vector3d& point,
                                               const Eigen::Vector3d& normal);
// The parameter s of the point origin + s axis closest to the ray (axis unit); nothing when
// the ray runs parallel to the axis.
std::optional<double> closest_on_axis(const Ray& ray, const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& axis);

}  // namespace isoemp::editor
