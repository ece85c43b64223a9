// isoemp edit SCENE --script FILE --headless: scripted editor sessions as a user would click
// through them (the documented way to write screenshot regression tests of the editor), and
// bad scripts as one line naming the line.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "app/editor/capture_files.h"
#include "render/png_image.h"
#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace {

namespace fs = std::filesystem;
using isoemp::test::asset;
using isoemp::test::run_isoemp;
using isoemp::test::temp_path;

// The BVH the scripts drop: 40 frames at 40 Hz, the hand turning 2 degrees a frame.
std::string bvh_file() { return isoemp::test::right_hand_bvh(40, 0.025, 2.0); }

int run_script(const std::string& scene, const std::string& name, const std::string& text,
               std::string* err) {
  const std::string script = isoemp::test::write_temp_file(name, text);
  return run_isoemp("edit " + scene + " --headless --size 1000x640 --threads 1 --script " + script,
                    err);
}

std::string real_c3d() { return asset("../../shared/data/mocap/gears_tour_average_iron.c3d"); }

TEST(EditScript, DropsAC3dAndPicksTwoMarkers) {
  if (!fs::exists(real_c3d())) GTEST_SKIP() << "no real capture at " << real_c3d();
  const std::string png = temp_path("script_c3d.png");
  fs::remove(png);
  std::string err;
  EXPECT_EQ(run_script(asset("scenes/letter_a_planar3r.json"), "c3d.isoemp",
                       "# a lab capture, two wrist markers for their mean\n"
                       "drop " +
                           real_c3d() +
                           "\n"
                           "pick demonstration.markers LWristTop,RWristTop\n"
                           "expect demonstration.markers [\"LWristTop\",\"RWristTop\"]\n"
                           "expect demonstration.origin \"first\"\n"
                           "expect-status \"following the mean of LWristTop, RWristTop\"\n"
                           "click \"Place near the robot\"\n"
                           "expect-status \"placed near the robot\"\n"
                           "screenshot " +
                           png + "\n",
                       &err),
            0)
      << err;
  const isoemp::Image image = isoemp::read_png(png);
  EXPECT_EQ(image.width, 1000);
  EXPECT_EQ(image.height, 640);
}

TEST(EditScript, DropsABvhAndPicksAJoint) {
  std::string err;
  EXPECT_EQ(run_script(asset("scenes/letter_a_planar3r.json"), "bvh.isoemp",
                       "drop " + bvh_file() +
                           "\n"
                           "pick demonstration.joint RightHand\n"
                           "expect demonstration.joint \"RightHand\"\n"
                           "expect demonstration.joint RightHand  # a bare word is text\n"
                           "run 1\n",
                       &err),
            0)
      << err;
}

TEST(EditScript, PastesAnAbsolutePathIntoTheDialog) {
  const std::string bvh = bvh_file();
  std::string err;
  EXPECT_EQ(run_script(asset("scenes/letter_a_planar3r.json"), "dialog.isoemp",
                       "click File/Import demonstration...\n"
                       "key ctrl+a\n"
                       "type \"/no/such/place/x.bvh\"\n"
                       "key enter\n"
                       "expect-status \"no such file or folder: /no/such/place/x.bvh\"\n"
                       "key ctrl+a\n"
                       "type \"" +
                           bvh +
                           "\"\n"
                           "key enter\n"
                           "expect-status \"right_hand.bvh placed at frame D\"\n"
                           "pick demonstration.joint RightHand\n",
                       &err),
            0)
      << err;
}

TEST(EditScript, ResizesAnObstacleAndUndoesIt) {
  std::string err;
  EXPECT_EQ(run_script(asset("scenes/letter_a_planar3r.json"), "resize.isoemp",
                       "set obstacles[0].radius 0.12\n"
                       "expect obstacles[0].radius 0.12\n"
                       "key ctrl+z\n"
                       "expect obstacles[0].radius 0.05\n"
                       "key ctrl+y\n"
                       "expect obstacles[0].radius 0.12\n",
                       &err),
            0)
      << err;
}

TEST(EditScript, RunsAndExports) {
  const std::string out = temp_path("script_results");
  fs::remove_all(out);
  std::string err;
  EXPECT_EQ(run_script(asset("scenes/letter_a_planar3r.json"), "export.isoemp",
                       "set weights.v1 2  # keep closer to the demonstration\n"
                       "run 3\n"
                       "export results " +
                           out +
                           "\n"
                           "expect-status \"results written to\"\n",
                       &err),
            0)
      << err;
  for (const char* f : {"summary.json", "joints.csv", "trajectory.csv", "costs.csv", "scene.json"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  // The exported scene has the edit made in the script.
  EXPECT_NE(isoemp::test::read_text_file(out + "/scene.json").find("\"v1\": 2"), std::string::npos);
}

TEST(EditScript, BadScriptsStopWithOneLineNamingTheLine) {
  const std::string scene = asset("scenes/letter_a_planar3r.json");
  struct Case {
    const char* text;
    const char* says;
  } cases[] = {
      {"set weights.v1 3\nfly away\n", ":2: unknown command 'fly'"},
      {"expect weights.v1 7\n", ":1: expected weights.v1 to be 7, it is "},
      {"\n# nothing\nclick \"Launch rockets\"\n",
       ":3: click: no button or menu item 'Launch rockets'"},
      {"set weights.nope 1\n", ":1: the scene has no field weights.nope"},
      {"run many\n", ":1: run: expected a number of updates >= 1, got many"},
      {"key ctrl+\xc3\xa9\n", ":1: key: expected a chord"},
      {"expect-status \"all is well\"\n",
       ":1: expected the status or a banner to say 'all is well'"},
      {"set weights.v1 \"unclosed\n", ":1: a quote is not closed"},
  };
  int i = 0;
  for (const Case& c : cases) {
    std::string err;
    const std::string name = "bad" + std::to_string(i++) + ".isoemp";
    EXPECT_EQ(run_script(scene, name, c.text, &err), 1) << c.text << err;
    EXPECT_NE(err.find(name + c.says), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
}

}  // namespace
