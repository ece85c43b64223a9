// The editor driven as a user would, frame by frame, on OSMesa with a scripted mouse and
// keyboard: dragging a handle moves frame D along one axis, Ctrl+Z takes it back, dragging
// empty space turns the camera, a click picks an obstacle.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <imgui.h>

#include "editor_host.h"
#include "render/png_image.h"
#include "support/test_paths.h"
#include "view_ray.h"

namespace isoemp::editor {
namespace {

// Ctrl + a letter, pressed for one frame and let go in the next.
void press_ctrl(EditorHost& host, char key) {
  for (bool down : {true, false}) {
    host.frame(1.0 / 60.0, [&] {
      ImGuiIO& io = ImGui::GetIO();
      io.KeyCtrl = down;
      io.KeysDown[static_cast<int>(key)] = down;
    });
  }
}

class EditorInteraction : public ::testing::Test {
 protected:
  EditorInteraction() {
    setenv("ISOEMP_CONFIG_DIR", test::temp_path("editor_interaction_config").c_str(), 1);
    EditorOptions options;
    options.scene = test::asset("scenes/letter_a_planar3r.json");
    options.interactive = false;
    options.threads = 1;
    host = std::make_unique<EditorHost>(options, true, 1000, 700);
    for (int i = 0; i < 4; ++i) {  // the first picture, framed
      host->frame(1.0 / 60.0);
      host->app().session().wait_idle();
    }
  }

  // The pixel of a point of W, in window coordinates.
  ImVec2 pixel(const Eigen::Vector3d& p) {
    const ViewRect& r = host->app().view_rect();
    const auto px = project(host->app().camera(), p, r.width, r.height);
    EXPECT_TRUE(px);
    return ImVec2(static_cast<float>(r.x + px->x()), static_cast<float>(r.y + px->y()));
  }

  void mouse(ImVec2 at, bool down, int frames = 1) {
    for (int i = 0; i < frames; ++i) {
      host->frame(1.0 / 60.0, [&] {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = at;
        io.MouseDown[0] = down;
      });
    }
  }

  void drag(ImVec2 from, ImVec2 to) {
    mouse(from, false);
    mouse(from, true);
    for (int k = 1; k <= 8; ++k) {
      mouse(ImVec2(from.x + (to.x - from.x) * k / 8, from.y + (to.y - from.y) * k / 8), true);
    }
    mouse(to, false);
  }

  std::unique_ptr<EditorHost> host;
};

TEST_F(EditorInteraction, DraggingTheXHandleMovesFrameDAlongXOnlyAndUndoRestoresIt) {
  EditorDocument& doc = host->app().document();
  doc.selection = {Selection::Kind::kFrameD, -1};
  const Eigen::Vector3d start = doc.scene().location.xyz;
  mouse(pixel(start), false);  // the handles appear

  // Halfway along the x arrow (80 px long on screen), then 50 px further along it.
  const ImVec2 c = pixel(start);
  const ImVec2 e = pixel(start + 0.01 * Eigen::Vector3d::UnitX());
  Eigen::Vector2d dir(e.x - c.x, e.y - c.y);
  dir.normalize();
  const ImVec2 grab(c.x + 40 * dir.x(), c.y + 40 * dir.y());
  drag(grab, ImVec2(grab.x + 50 * dir.x(), grab.y + 50 * dir.y()));

  const Eigen::Vector3d moved = doc.scene().location.xyz;
  EXPECT_GT(moved.x() - start.x(), 0.01);
  EXPECT_EQ(moved.y(), start.y());
  EXPECT_EQ(moved.z(), start.z());
  EXPECT_TRUE(doc.dirty());

  press_ctrl(*host, 'Z');
  EXPECT_EQ(doc.scene().location.xyz, start);  // the whole drag was one step
  EXPECT_FALSE(doc.dirty());
}

TEST_F(EditorInteraction, DraggingEmptySpaceOrbitsAndAClickPicksAnObstacle) {
  const ViewRect r = host->app().view_rect();
  const double azimuth = host->app().camera().azimuth;
  drag(ImVec2(r.x + 20, r.y + r.height - 20), ImVec2(r.x + 120, r.y + r.height - 20));
  EXPECT_NE(host->app().camera().azimuth, azimuth);

  EditorDocument& doc = host->app().document();
  doc.add_obstacle(Obstacle::Type::kSphere, doc.scene().location.xyz + Eigen::Vector3d(0, 0, 0.2));
  doc.selection = {};
  host->frame(1.0 / 60.0);
  const ImVec2 at = pixel(doc.scene().obstacles.back().pose.translation());
  mouse(at, false);
  mouse(at, true);
  mouse(at, false);
  EXPECT_EQ(doc.selection.kind, Selection::Kind::kObstacle);
  EXPECT_EQ(doc.selection.index, static_cast<int>(doc.scene().obstacles.size()) - 1);
}

TEST_F(EditorInteraction, ExportsResultsAScreenshotAndFrames) {
  namespace fs = std::filesystem;
  host->app().session().step(2);
  host->app().session().wait_idle();
  host->frame(1.0 / 60.0);
  const std::string out = test::temp_path("editor_export");
  fs::remove_all(out);
  host->app().use_path("results", out + "/results");
  host->app().use_path("screenshot", out + "/view.png");
  host->app().use_path("frames", out + "/frames");
  host->frame(1.0 / 60.0);  // pictures are drawn with the view
  for (const char* f : {"summary.json", "joints.csv", "trajectory.csv", "costs.csv", "scene.json"})
    EXPECT_TRUE(fs::exists(out + "/results/" + f)) << f;
  const Image view = read_png(out + "/view.png");
  EXPECT_EQ(view.width, static_cast<int>(host->app().view_rect().width));
  EXPECT_TRUE(fs::exists(out + "/frames/frame_0000.png"));
  EXPECT_TRUE(fs::exists(out + "/frames/frame_0059.png"));
}

TEST(EditorAutosave, UnsavedChangesReachTheRecoveryFileAndSavingClearsIt) {
  namespace fs = std::filesystem;
  const std::string config = test::temp_path("editor_autosave_config");
  fs::remove_all(config);
  setenv("ISOEMP_CONFIG_DIR", config.c_str(), 1);
  const std::string scene = test::temp_path("editor_autosave/letter.json");
  {
    EditorDocument source;
    source.open(test::asset("scenes/letter_a_planar3r.json"));
    source.save_as(scene);
  }
  EditorOptions options;
  options.scene = scene;
  options.threads = 1;
  EditorHost host(options, true, 800, 600);  // interactive: autosave on
  host.frame(1.0 / 60.0);
  EditorDocument& doc = host.app().document();
  doc.add_obstacle(Obstacle::Type::kSphere, Eigen::Vector3d(0.5, 0.5, 0.1));
  host.frame(1.0);  // not yet: autosave waits 5 s
  EXPECT_FALSE(fs::exists(config + "/recovery.json"));
  host.frame(5.0);
  ASSERT_TRUE(fs::exists(config + "/recovery.json"));
  const auto recovery = UserFiles(config).read_recovery();
  ASSERT_TRUE(recovery);
  EXPECT_EQ(recovery->original_path, scene);
  EXPECT_EQ(recovery->scene.obstacles.size(), doc.scene().obstacles.size());

  press_ctrl(host, 'S');
  EXPECT_FALSE(doc.dirty());
  EXPECT_FALSE(fs::exists(config + "/recovery.json"));
  EXPECT_EQ(load_scene(scene).obstacles.size(), doc.scene().obstacles.size());
  EXPECT_EQ(UserFiles(config).recent().front(), fs::absolute(scene).lexically_normal().string());
}

}  // namespace
}  // namespace isoemp::editor
