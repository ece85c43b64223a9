// The editor in a real GLFW window (ctest runs it under xvfb-run): it opens a scene, runs a
// few updates live on the worker thread, and saves a screenshot of the window; a script picks
// two markers of a dropped capture with the mouse, through ImGui, and presses the picker's Use.
#include <cstdlib>

#include <gtest/gtest.h>

#include "capture_files.h"
#include "editor_loop.h"
#include "editor_script.h"
#include "render/png_image.h"
#include "support/test_paths.h"

namespace isoemp::editor {
namespace {

TEST(EditorWindow, RunsUpdatesLiveAndSavesAScreenshot) {
  setenv("ISOEMP_CONFIG_DIR", test::temp_path("editor_window_config").c_str(), 1);
  EditorLaunch launch;
  launch.options.scene = test::asset("scenes/letter_a_planar3r.json");
  launch.options.interactive = false;
  launch.width = 900;
  launch.height = 600;
  launch.updates = 3;
  launch.png = test::temp_path("editor_window.png");
  run_editor(launch);

  const Image image = read_png(launch.png);
  ASSERT_EQ(image.width, 900);
  ASSERT_EQ(image.height, 600);
  // Dark panels at both sides, the light 3D view between them.
  const auto pixel = [&](int x, int y) { return image.rgba.data() + 4 * (y * image.width + x); };
  EXPECT_LT(pixel(20, 300)[0], 80);
  EXPECT_LT(pixel(880, 500)[0], 80);
  EXPECT_GT(pixel(450, 590 - 40)[0], 180);
}

TEST(EditorWindow, AScriptPressesThePickersUseWithTheMouse) {
  setenv("ISOEMP_CONFIG_DIR", test::temp_path("editor_window_config").c_str(), 1);
  EditorLaunch launch;
  launch.options.scene = test::asset("scenes/letter_a_planar3r.json");
  launch.options.interactive = false;
  launch.options.threads = 1;
  launch.width = 1000;
  launch.height = 640;
  launch.script = test::wrist_pick_script("window_picker.isoemp");
  try {
    run_editor(launch);
  } catch (const ScriptFailure& f) {
    FAIL() << f.message;
  }
}

}  // namespace
}  // namespace isoemp::editor
