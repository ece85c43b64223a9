#include "render/render_frame.h"

#include <gtest/gtest.h>

#include "optim/rollout.h"
#include "render/orbit_camera.h"
#include "render/png_image.h"
#include "scene/problem_builder.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

TEST(RenderFrame, ShowsEveryPartOfASearchState) {
  Scene scene = load_scene(test::asset("scenes/golf_lwr4.json"));
  scene.via_points.front().speed = 2.0;
  scene.demonstration.time_scale = 1.0;  // the capture's own 120 Hz clock
  const auto problem = build_problem(scene);
  RolloutWorkspace ws(*problem);
  Rollout r;
  run_rollout(*problem, problem->theta0, 1, ws, r);
  const Snapshot s = to_snapshot(std::move(r));
  FrameOptions options;
  options.ghosts = 4;
  options.time = 1.0;
  const RenderFrame frame = make_render_frame(*problem, s, options);
  ASSERT_EQ(frame.lines.size(), 3u);  // demonstration, adapted, reached
  EXPECT_EQ(frame.lines[0].points.size(), 360u);
  EXPECT_EQ(frame.lines[2].colors.size(), 360u);  // one residual colour per step
  EXPECT_EQ(frame.poses.size(), 5u);
  EXPECT_EQ(frame.poses.front().q, s.q.row(120).transpose());  // t = 1 s at 120 Hz
  EXPECT_LT(frame.poses[1].alpha, 1.0f);
  EXPECT_EQ(frame.obstacles.size(), 2u);
  ASSERT_EQ(frame.markers.size(), 1u);
  ASSERT_TRUE(frame.markers[0].arrow.has_value());
  EXPECT_NEAR(frame.markers[0].arrow->norm(), 0.2, 1e-12);
  EXPECT_EQ(frame.axes.size(), 2u);
  EXPECT_TRUE(frame.bounds().contains(Eigen::Vector3d(0, 0, 1.0)));  // the arm's height
}

TEST(RenderFrame, ResidualColoursRunFromGreenToRed) {
  const Eigen::Vector4f zero = residual_color(0.0), far = residual_color(1.0);
  EXPECT_GT(zero[1], zero[0]);
  EXPECT_GT(far[0], far[1]);
  EXPECT_EQ(residual_color(0.05), residual_color(0.5));
}

TEST(OrbitCamera, LooksAtItsTargetAndFramesBoxes) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 2));
  const OrbitCamera c = OrbitCamera::framing(box, 4.0 / 3.0);
  const Eigen::Matrix4f vp = c.projection(4.0 / 3.0) * c.view();
  const Eigen::Vector4f centre = vp * Eigen::Vector4f(0, 0, 1, 1);
  EXPECT_NEAR(centre.x() / centre.w(), 0.0f, 1e-5);
  EXPECT_NEAR(centre.y() / centre.w(), 0.0f, 1e-5);
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
    const Eigen::Vector4f q = vp * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
    EXPECT_LE(std::abs(q.x() / q.w()), 1.0f) << corner;
    EXPECT_LE(std::abs(q.y() / q.w()), 1.0f) << corner;
  }
}

TEST(OrbitCamera, FitsPointsTightlyAndCentred) {
  // A long thin bar: its bounding sphere would leave most of the view empty.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= 20; ++i) points.emplace_back(0.1 * i, 0.3, 0.5);
  const double aspect = 4.0 / 3.0;
  const OrbitCamera c = OrbitCamera::fitting(points, aspect, 1.2, 0.4, 0.9);
  const Eigen::Matrix4f vp = c.projection(aspect) * c.view();
  double x0 = 1, x1 = -1, y0 = 1, y1 = -1;
  for (const auto& p : points) {
    const Eigen::Vector4f q = vp * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
    x0 = std::min<double>(x0, q.x() / q.w());
    x1 = std::max<double>(x1, q.x() / q.w());
    y0 = std::min<double>(y0, q.y() / q.w());
    y1 = std::max<double>(y1, q.y() / q.w());
  }
  EXPECT_NEAR(x0 + x1, 0.0, 1e-3);  // centred
  EXPECT_NEAR(y0 + y1, 0.0, 1e-3);
  EXPECT_LE(std::max({-x0, x1, -y0, y1}), 0.9 + 1e-6);   // all in view
  EXPECT_NEAR(std::max({-x0, x1, -y0, y1}), 0.9, 1e-3);  // and touching the margin
  const OrbitCamera loose = OrbitCamera::framing(
      Eigen::AlignedBox3d(Eigen::Vector3d(0, 0.3, 0.5), Eigen::Vector3d(2, 0.3, 0.5)), aspect, 1.2,
      0.4);
  EXPECT_LT(c.distance, 0.8 * loose.distance);
}

TEST(PngImage, RoundTrips) {
  Image image{3, 2, {}};
  for (int i = 0; i < 24; ++i) image.rgba.push_back(static_cast<std::uint8_t>(i * 10));
  const std::string path = test::temp_path("round.png");
  write_png(path, image);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.rgba, image.rgba);
}

}  // namespace
}  // namespace isoemp
