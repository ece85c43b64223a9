// A one-sample view is drawn straight into a framebuffer with depth (the editor's window while
// things move) and must look as when drawn in the renderer's buffers and copied.
#include <gtest/gtest.h>

#include "optim/rollout.h"
#include "render/gl_context.h"
#include "render/render_frame.h"
#include "render/renderer.h"
#include "scene/problem_builder.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

constexpr int kWindowWidth = 400, kWindowHeight = 300;
constexpr int kX = 90, kY = 50, kWidth = 240, kHeight = 180;  // the view, GL coordinates

RenderFrame golf_frame() {
  const auto problem = build_problem(load_scene(test::asset("scenes/golf_lwr4.json")));
  RolloutWorkspace workspace(*problem);
  Rollout clean;
  run_rollout(*problem, problem->theta0, 1, workspace, clean);
  return make_render_frame(*problem, to_snapshot(std::move(clean)), FrameOptions{});
}

OrbitCamera golf_camera() {
  OrbitCamera c;
  c.azimuth = -1.0;
  c.elevation = 0.4;
  c.distance = 3.0;
  c.target = Eigen::Vector3d(0.3, 0, 0.5);
  return c;
}

TEST(RendererInPlace, AOneSampleViewDrawnInTheWindowMatchesTheCopiedOneAndLeavesTheRest) {
  const auto context = make_offscreen_context(kWindowWidth, kWindowHeight);
  Renderer renderer;
  renderer.set_samples(0);
  const RenderFrame frame = golf_frame();
  const OrbitCamera camera = golf_camera();
  const Eigen::Vector3f backdrop(0.16f, 0.17f, 0.19f);

  // The copy: render_image's framebuffer has no depth, so the renderer draws in its own
  // buffers and copies.
  const Image copied = renderer.render_image(frame, camera, kWidth, kHeight, 0);

  // In place: the window has depth.
  begin_window_frame(kWindowWidth, kWindowHeight, backdrop);
  renderer.draw(frame, camera, kWidth, kHeight, kX, kY);
  EXPECT_FALSE(renderer.redraw(kX, kY)) << "a picture drawn in place is not kept";
  const Image window = read_window(kWindowWidth, kWindowHeight);
  const Image in_place = read_framebuffer(kX, kY, kWidth, kHeight);

  // The same picture but for the edges of a few thin lines, whose window coordinates round
  // differently by the rectangle's offset: 108 of 172,800 channel values here.
  ASSERT_EQ(in_place.rgba.size(), copied.rgba.size());
  size_t differing = 0;
  for (size_t i = 0; i < in_place.rgba.size(); ++i) {
    differing += std::abs(in_place.rgba[i] - copied.rgba[i]) > 2 ? 1 : 0;
  }
  EXPECT_LT(differing, in_place.rgba.size() / 200) << "of " << in_place.rgba.size();

  // Outside the view the window keeps its backdrop: the view's clear is scissored. Rows of
  // `window` run top down.
  const int backdrop_rgb[3] = {41, 43, 48};  // 0.16, 0.17, 0.19 of 255, rounded
  int outside = 0, kept = 0;
  for (int row = 0; row < kWindowHeight; ++row) {
    const int y = kWindowHeight - 1 - row;
    for (int x = 0; x < kWindowWidth; ++x) {
      if (x >= kX && x < kX + kWidth && y >= kY && y < kY + kHeight) continue;
      const size_t i = (static_cast<size_t>(row) * kWindowWidth + x) * 4;
      bool same = true;
      for (int c = 0; c < 3; ++c) same &= std::abs(window.rgba[i + c] - backdrop_rgb[c]) <= 1;
      ++outside;
      kept += same ? 1 : 0;
    }
  }
  EXPECT_EQ(kept, outside);
  // And the view itself was drawn: its clear colour and the scene, not the backdrop.
  const size_t centre = (static_cast<size_t>(kHeight / 2) * kWidth + kWidth / 2) * 4;
  EXPECT_GT(in_place.rgba[centre], 100);
}

}  // namespace
}  // namespace isoemp
