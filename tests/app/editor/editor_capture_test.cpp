// A real capture in a few clicks, driven frame by frame on OSMesa: a dropped C3D opens the
// marker picker, its preview is drawn before any search, two markers become one undo step; a
// BVH's joint is picked from its tree; the file dialog takes a pasted absolute path and its
// name field answers Home/End/Ctrl+A/C/V; frame D is placed near the robot.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <imgui.h>

#include "capture_files.h"
#include "editor_host.h"
#include "headless_platform.h"
#include "render/render_frame.h"
#include "support/test_paths.h"
#include "via_point_phase.h"
#include "view_ray.h"

namespace isoemp::editor {
namespace {

namespace fs = std::filesystem;

std::string real_c3d() {
  return test::asset("../../shared/data/mocap/gears_tour_average_iron.c3d");
}

class EditorCapture : public ::testing::Test {
 protected:
  EditorCapture() {
    setenv("ISOEMP_CONFIG_DIR", test::temp_path("editor_capture_config").c_str(), 1);
    EditorOptions options;
    options.scene = test::asset("scenes/golf_lwr4.json");
    options.interactive = false;
    options.threads = 1;
    host = std::make_unique<EditorHost>(options, true, 1100, 720);
    settle();
  }
  void settle(int frames = 3) {
    for (int i = 0; i < frames; ++i) {
      host->frame(1.0 / 60.0);
      host->app().session().wait_idle();
    }
  }
  // One key pressed for a frame and let go in the next, with Ctrl held or not.
  void key(int code, bool ctrl = false) {
    for (bool down : {true, false}) {
      host->frame(1.0 / 60.0, [&] {
        ImGuiIO& io = ImGui::GetIO();
        io.KeyCtrl = ctrl && down;
        io.KeysDown[code] = down;
      });
    }
  }
  void type(const std::string& text) {
    host->frame(1.0 / 60.0, [&] { ImGui::GetIO().AddInputCharactersUTF8(text.c_str()); });
  }
  // Pixels of the view in the preview's teal (valid samples).
  int teal_pixels() {
    const Image image = host->screenshot();
    const ViewRect& r = host->app().view_rect();
    int n = 0;
    for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.height); ++y) {
      for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.width); ++x) {
        const std::uint8_t* p = &image.rgba[(static_cast<size_t>(y) * image.width + x) * 4];
        n += p[0] < 50 && p[1] > 120 && p[1] < 185 && p[2] > 120 && p[2] < 185 &&
             std::abs(p[1] - p[2]) < 20;
      }
    }
    return n;
  }
  std::unique_ptr<EditorHost> host;
};

TEST_F(EditorCapture, ADroppedC3dOpensThePickerShowsThePreviewAndTwoMarkersAreOneStep) {
  if (!fs::exists(real_c3d())) GTEST_SKIP() << "no real capture at " << real_c3d();
  EditorApp& app = host->app();
  Scene no_via = app.document().scene();  // its via-point lies past the capture's end
  no_via.via_points.clear();
  app.document().edit(no_via, "no via-points");
  const std::string before = app.document().scene().demonstration.file;
  app.drop_files({real_c3d()});
  ASSERT_TRUE(app.picker_open());
  EXPECT_EQ(app.picker().info().points.size(), 38u);
  settle();
  const int without = teal_pixels();
  app.picker().choose_labels({"LWristTop", "RWristTop"});
  settle();
  const int with = teal_pixels();
  EXPECT_GT(with, without + 200) << "the preview of the chosen markers is drawn";
  EXPECT_TRUE(app.session().view()->history.empty() || !app.session().view()->error.empty())
      << "no search before the pick";

  app.use_picker();
  EXPECT_FALSE(app.picker_open());
  EXPECT_EQ(app.document().scene().demonstration.options.markers,
            (std::vector<std::string>{"LWristTop", "RWristTop"}));
  settle();
  EXPECT_TRUE(app.session().view()->error.empty()) << app.session().view()->error;
  ASSERT_TRUE(app.session().view()->latest());
  // The first sample of the mean at frame D (demonstration.origin "first").
  const Scene& s = app.document().scene();
  EXPECT_EQ(s.demonstration.options.origin, "first");
  EXPECT_LT((app.session().view()->problem->X_H.row(0)).norm(), 1e-9);

  ASSERT_TRUE(app.document().undo());  // the pick, one step
  EXPECT_TRUE(app.document().scene().demonstration.options.markers.empty());
  ASSERT_TRUE(app.document().undo());  // the drop
  EXPECT_EQ(app.document().scene().demonstration.file, before);
  settle(1);
  EXPECT_FALSE(app.picker_open());
}

TEST_F(EditorCapture, ViaPointsMoveToTheSamePhaseOfADroppedCaptureOfAnotherDuration) {
  if (!fs::exists(real_c3d())) GTEST_SKIP() << "no real capture at " << real_c3d();
  EditorApp& app = host->app();
  const double time = app.document().scene().via_points.at(0).time;  // of the 3 s swing
  app.drop_files({real_c3d()});
  ASSERT_TRUE(app.picker_open());
  app.picker().choose_labels({"LWristTop", "RWristTop"});
  app.use_picker();
  const Scene& s = app.document().scene();
  // The 1.8 s driver swing: the ball at the same phase of it, and the status bar says so.
  const std::optional<double> duration = capture_duration(s);
  ASSERT_TRUE(duration);
  EXPECT_NEAR(*duration, 1.82, 0.02);
  EXPECT_NEAR(s.via_points[0].time, time * *duration / 2.991667, 1e-6);
  EXPECT_NE(app.status_text().find("1 via-point moved to the same phase"), std::string::npos)
      << app.status_text();
  settle();
  EXPECT_TRUE(app.session().view()->error.empty()) << app.session().view()->error;
  ASSERT_TRUE(app.session().view()->latest());  // the search runs without editing them
  ASSERT_TRUE(app.document().undo());           // the pick and the move: one step
  EXPECT_DOUBLE_EQ(app.document().scene().via_points[0].time, time);
}

TEST_F(EditorCapture, ADroppedBvhOpensTheJointTreeAndAJointIsPicked) {
  EditorApp& app = host->app();
  app.drop_files({test::right_hand_bvh()});
  ASSERT_TRUE(app.picker_open());
  ASSERT_TRUE(app.picker().joints());
  settle();
  app.picker().choose_labels({"RightHand"});
  app.use_picker();
  EXPECT_EQ(app.document().scene().demonstration.options.joint, "RightHand");
}

TEST_F(EditorCapture, TheFileDialogTakesAPastedAbsolutePathAndItsNameFieldEditsWithKeys) {
  EditorApp& app = host->app();
  const std::string bvh = test::right_hand_bvh();
  FileDialog& dialog = app.file_dialog();
  dialog.open("Import demonstration", "demonstration", {".csv", ".trc", ".c3d", ".bvh"},
              test::asset("scenes/golf_lwr4.json"), false);
  settle(2);  // the name field has the keyboard, its text selected
  EXPECT_EQ(dialog.name(), "golf_lwr4.json");
  // Only the purpose's extensions are listed.
  for (const std::string& f : dialog.files()) EXPECT_NE(fs::path(f).extension(), ".json") << f;

  // Editing keys: typing replaces the selection; Ctrl+A, Ctrl+C, End, Home, Ctrl+V.
  type("abc");
  EXPECT_EQ(dialog.name(), "abc");
  key('A', true);
  key('C', true);
  key(kKeyEnd);
  type("X");
  EXPECT_EQ(dialog.name(), "abcX");
  key(kKeyHome);
  type("Y");
  EXPECT_EQ(dialog.name(), "YabcX");
  key(kKeyHome);
  key('V', true);
  EXPECT_EQ(dialog.name(), "abcYabcX");

  // Something that does not exist says so and keeps the dialog open.
  key('A', true);
  type("/no/such/folder/swing.bvh");
  key(kKeyEnter);
  EXPECT_TRUE(dialog.is_open());
  EXPECT_EQ(dialog.message(), "no such file or folder: /no/such/folder/swing.bvh");

  // A folder typed there opens it.
  key('A', true);
  type(fs::path(bvh).parent_path().string());
  key(kKeyEnter);
  EXPECT_EQ(dialog.folder(), fs::path(bvh).parent_path().string());
  EXPECT_NE(
      std::find(dialog.files().begin(), dialog.files().end(), fs::path(bvh).filename().string()),
      dialog.files().end());

  // A pasted absolute path is taken as it is, not joined to the listed folder.
  dialog.list(test::asset("scenes"));
  key('A', true);
  type(bvh);
  key(kKeyEnter);
  EXPECT_FALSE(dialog.is_open());
  EXPECT_EQ(app.document().scene().resolve(app.document().scene().demonstration.file),
            fs::path(bvh).lexically_normal().string());
  EXPECT_TRUE(app.picker_open());  // a BVH: its joints to pick
}

TEST_F(EditorCapture, TheFirstViewFitsTheRobotAndThePathsNotTheGrid) {
  // The robot over its motion and the paths, projected with the editor's first camera: all in
  // the view, and spanning at least half of its smaller side.
  EditorApp& app = host->app();
  const auto view = app.session().view();
  ASSERT_TRUE(view->problem && view->latest());
  FrameOptions options;
  options.ghosts = 6;
  RenderFrame frame = make_render_frame(*view->problem, *view->latest(), options);
  frame.obstacles.clear();
  frame.axes.clear();
  frame.markers.clear();
  const ViewRect& r = app.view_rect();
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector3d& p : frame.extent_points()) {
    const auto px = project(app.camera(), p, r.width, r.height);
    ASSERT_TRUE(px);
    box.extend(*px);
  }
  EXPECT_GE(box.min().minCoeff(), 0.0);
  EXPECT_LE(box.max().x(), r.width);
  EXPECT_LE(box.max().y(), r.height);
  EXPECT_GE(box.sizes().maxCoeff(), 0.5 * std::min(r.width, r.height))
      << box.sizes().transpose() << " of " << r.width << " x " << r.height;
}

TEST_F(EditorCapture, PlaceNearTheRobotIsOneUndoStep) {
  EditorApp& app = host->app();
  Scene far = app.document().scene();
  far.location.xyz += Eigen::Vector3d(3, 2, 1);
  app.document().edit(far, "far away");
  settle();
  app.place_near_robot();
  const Eigen::Vector3d placed = app.document().scene().location.xyz;
  EXPECT_GT((placed - far.location.xyz).norm(), 2.0);
  EXPECT_LT(placed.head<2>().norm(), 0.8) << placed.transpose();  // around the robot's axis
  settle();
  EXPECT_LT(app.session().view()->latest()->e.mean(), 0.5) << "the robot reaches much of it now";
  ASSERT_TRUE(app.document().undo());
  EXPECT_EQ(app.document().scene().location.xyz, far.location.xyz);
}

}  // namespace
}  // namespace isoemp::editor
