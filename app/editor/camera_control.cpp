#include "camera_control.h"

#include <algorithm>
#include <cmath>

namespace isoemp::editor {
namespace {

constexpr double kRadiansPerPixel = 0.008;
constexpr double kMaxElevation = 1.55;  // short of the pole, where "up" turns

void camera_axes(const OrbitCamera& c, Eigen::Vector3d& right, Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (c.target - c.eye()).normalized();
  Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  if (std::abs(f.dot(z)) > 0.999) z = Eigen::Vector3d::UnitY();
  right = f.cross(z).normalized();
  up = right.cross(f);
}

}  // namespace

void orbit(OrbitCamera& camera, double dx, double dy) {
  camera.azimuth -= dx * kRadiansPerPixel;
  camera.elevation =
      std::clamp(camera.elevation + dy * kRadiansPerPixel, -kMaxElevation, kMaxElevation);
}

void pan(OrbitCamera& camera, double dx, double dy, int height) {
  Eigen::Vector3d right, up;
  camera_axes(camera, right, up);
  // Metres per pixel at the target's depth.
  const double scale = 2.0 * camera.distance * std::tan(0.5 * camera.fov_y) / std::max(height, 1);
  camera.target += scale * (-dx * right + dy * up);
}

void zoom(OrbitCamera& camera, double wheel_steps) {
  camera.distance = std::clamp(camera.distance * std::pow(0.88, wheel_steps), 0.05, 500.0);
}

OrbitCamera preset_view(const OrbitCamera& camera, ViewPreset preset) {
  OrbitCamera c = camera;
  switch (preset) {
    case ViewPreset::kTop:
      c.azimuth = 0.0;
      c.elevation = kMaxElevation;
      break;
    case ViewPreset::kFront:  // from +x, looking back at the robot along -x
      c.azimuth = 0.0;
      c.elevation = 0.0;
      break;
    case ViewPreset::kSide:  // from -y, x to the right
      c.azimuth = -0.5 * M_PI;
      c.elevation = 0.0;
      break;
  }
  return c;
}

}  // namespace isoemp::editor
