// The window context the editor uses: a real GLFW window (run under xvfb-run by ctest), the
// same renderer as headless, the same picture.
#include "render/glfw_window_context.h"

#include <gtest/gtest.h>

#include "render/renderer.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

TEST(GlfwWindowContext, OpensAWindowAndTheRendererDrawsInIt) {
  GlfwWindowContext window("isoemp test", 320, 240);
  EXPECT_GT(window.width(), 0);
  EXPECT_GT(window.height(), 0);
  EXPECT_NE(window.description().find("OpenGL"), std::string::npos);
  Renderer renderer;
  RenderFrame frame;
  frame.robot =
      std::make_shared<RobotModel>(RobotModel::from_urdf_file(test::asset("robots/irb140.urdf")));
  frame.poses.push_back({Eigen::VectorXd::Zero(6), 1.0f, {}});
  const OrbitCamera camera = OrbitCamera::framing(frame.bounds(), 320.0 / 240.0);
  renderer.draw(frame, camera, window.width(), window.height());  // into the window itself
  window.present();
  window.poll_events();
  const Image image = renderer.render_image(frame, camera, 320, 240);
  int orange = 0;  // the IRB 140's paint
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    orange += image.rgba[i] > 180 && image.rgba[i + 1] > 60 && image.rgba[i + 1] < 160 &&
              image.rgba[i + 2] < 60;
  }
  EXPECT_GT(orange, 500);
  EXPECT_FALSE(window.should_close());
  window.request_close();
  EXPECT_TRUE(window.should_close());
  EXPECT_TRUE(window.take_dropped_files().empty());
}

}  // namespace
}  // namespace isoemp
