// The view's camera gestures and picking rays.
#include <gtest/gtest.h>

#include "camera_control.h"
#include "view_ray.h"

namespace isoemp::editor {
namespace {

OrbitCamera camera() {
  OrbitCamera c;
  c.azimuth = 0.7;
  c.elevation = 0.4;
  c.distance = 2.5;
  c.target = Eigen::Vector3d(0.3, -0.2, 0.5);
  return c;
}

TEST(ViewRay, ThePixelOfAPointCastsARayThroughIt) {
  const OrbitCamera c = camera();
  const Eigen::Vector3d p(0.6, 0.1, 0.2);
  const auto px = project(c, p, 640, 480);
  ASSERT_TRUE(px);
  const Ray ray = pixel_ray(c, px->x(), px->y(), 640, 480);
  const Eigen::Vector3d to = p - ray.origin;
  EXPECT_LT((to - to.dot(ray.direction) * ray.direction).norm(), 1e-6);  // float matrices
  EXPECT_FALSE(project(c, c.eye() - (c.target - c.eye()), 640, 480));    // behind the camera
}

TEST(ViewRay, AxisAndPlaneDragsFollowTheRay) {
  const Ray ray{Eigen::Vector3d(0, 0, 5), Eigen::Vector3d(0, 0, -1)};
  const auto hit = intersect_plane(ray, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(hit);
  EXPECT_TRUE(hit->isApprox(Eigen::Vector3d(0, 0, 1)));
  const Ray slanted{Eigen::Vector3d(2, 1, 3), Eigen::Vector3d(0, 0, -1)};
  const auto s = closest_on_axis(slanted, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  ASSERT_TRUE(s);
  EXPECT_NEAR(*s, 2.0, 1e-12);
  EXPECT_FALSE(closest_on_axis(slanted, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()));
}

TEST(CameraControl, OrbitPanZoomAndPresets) {
  OrbitCamera c = camera();
  orbit(c, 0, -10000);  // far past the pole: clamped short of it
  EXPECT_LT(c.elevation, 1.56);
  EXPECT_GT(c.elevation, -1.56);
  const double d = c.distance;
  zoom(c, 1);
  EXPECT_LT(c.distance, d);
  zoom(c, -1);
  EXPECT_NEAR(c.distance, d, 1e-12);

  // A pan moves the target by what the mouse moved, at the target's depth.
  OrbitCamera p = camera();
  const auto before = project(p, p.target, 640, 480);
  const Eigen::Vector3d old_target = p.target;
  pan(p, 40, 0, 480);
  const auto after = project(p, old_target, 640, 480);
  EXPECT_NEAR(after->x() - before->x(), 40.0, 1e-3);
  EXPECT_NEAR(after->y() - before->y(), 0.0, 1e-3);

  const OrbitCamera top = preset_view(camera(), ViewPreset::kTop);
  EXPECT_GT(top.eye().z() - top.target.z(), 0.99 * top.distance);
  const OrbitCamera side = preset_view(camera(), ViewPreset::kSide);
  EXPECT_NEAR(side.eye().y() - side.target.y(), -side.distance, 1e-9);
}

}  // namespace
}  // namespace isoemp::editor
