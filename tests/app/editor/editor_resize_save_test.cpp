// The editor driven frame by frame on OSMesa: an obstacle's resize grips (sphere radius, box
// size, capsule ends) are one undo step each, and Save As from "Unsaved changes" carries on
// with the quit that asked for it.
#include <filesystem>

#include <gtest/gtest.h>
#include <imgui.h>

#include "editor_host.h"
#include "headless_platform.h"
#include "resize_handles.h"
#include "support/test_paths.h"
#include "view_ray.h"

namespace isoemp::editor {
namespace {

namespace fs = std::filesystem;

class EditorResize : public ::testing::Test {
 protected:
  EditorResize() {
    setenv("ISOEMP_CONFIG_DIR", test::temp_path("editor_resize_config").c_str(), 1);
    EditorOptions options;
    options.scene = test::asset("scenes/letter_a_planar3r.json");
    options.interactive = false;
    options.threads = 1;
    host = std::make_unique<EditorHost>(options, true, 1000, 700);
    for (int i = 0; i < 4; ++i) {
      host->frame(1.0 / 60.0);
      host->app().session().wait_idle();
    }
  }
  ImVec2 pixel(const Eigen::Vector3d& p) {
    const ViewRect& r = host->app().view_rect();
    const auto px = project(host->app().camera(), p, r.width, r.height);
    EXPECT_TRUE(px);
    return px ? ImVec2(static_cast<float>(r.x + px->x()), static_cast<float>(r.y + px->y()))
              : ImVec2(0, 0);
  }
  void mouse(ImVec2 at, bool down) {
    host->frame(1.0 / 60.0, [&] {
      ImGuiIO& io = ImGui::GetIO();
      io.MousePos = at;
      io.MouseDown[0] = down;
    });
  }
  void drag(ImVec2 from, ImVec2 to) {
    mouse(from, false);
    mouse(from, true);
    for (int k = 1; k <= 8; ++k)
      mouse(ImVec2(from.x + (to.x - from.x) * k / 8, from.y + (to.y - from.y) * k / 8), true);
    mouse(to, false);
  }
  // Drags the grip of that kind of the selected obstacle `pixels` further out along its axis.
  void drag_grip(ResizeHandle::Kind kind, float pixels) {
    EditorDocument& doc = host->app().document();
    const Obstacle& o = doc.scene().obstacles.at(doc.selection.index);
    const auto& cam = host->app().camera();
    const Eigen::Vector3d forward = (cam.target - cam.eye()).normalized();
    const Eigen::Vector3d side = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
    for (const ResizeHandle& g : resize_handles(o, side)) {
      if (g.kind != kind) continue;
      const ImVec2 a = pixel(g.position), b = pixel(g.position + 0.01 * g.axis);
      Eigen::Vector2d dir(b.x - a.x, b.y - a.y);
      dir.normalize();
      mouse(a, false);  // hover: the grip lights
      drag(a, ImVec2(a.x + pixels * dir.x(), a.y + pixels * dir.y()));
      return;
    }
    ADD_FAILURE() << "no such grip";
  }
  std::unique_ptr<EditorHost> host;
};

TEST_F(EditorResize, GripsResizeSphereBoxAndCapsuleAndUndoTakesEachBack) {
  EditorDocument& doc = host->app().document();
  const Eigen::Vector3d at = doc.scene().location.xyz + Eigen::Vector3d(0.1, 0.1, 0.15);

  doc.add_obstacle(Obstacle::Type::kSphere, at);
  host->frame(1.0 / 60.0);
  const double r0 = doc.scene().obstacles.back().radius;
  drag_grip(ResizeHandle::Kind::kRadius, 40);
  const Obstacle sphere = doc.scene().obstacles.back();
  EXPECT_GT(sphere.radius, r0 + 0.02);
  EXPECT_EQ(sphere.pose.translation(), at);  // resized, not moved
  EXPECT_TRUE(host->app().document().undo());
  EXPECT_EQ(doc.scene().obstacles.back().radius, r0);  // the whole drag was one step
  doc.delete_selected();

  doc.add_obstacle(Obstacle::Type::kBox, at);
  host->frame(1.0 / 60.0);
  const Eigen::Vector3d s0 = doc.scene().obstacles.back().size;
  drag_grip(ResizeHandle::Kind::kBoxX, 40);
  const Eigen::Vector3d s1 = doc.scene().obstacles.back().size;
  EXPECT_GT(s1.x(), s0.x() + 0.02);
  EXPECT_EQ(s1.y(), s0.y());
  EXPECT_EQ(s1.z(), s0.z());
  drag_grip(ResizeHandle::Kind::kBoxZ, -20);  // inwards
  EXPECT_LT(doc.scene().obstacles.back().size.z(), s0.z());
  doc.undo();
  EXPECT_EQ(doc.scene().obstacles.back().size, s1);
  doc.undo();
  EXPECT_EQ(doc.scene().obstacles.back().size, s0);
  doc.delete_selected();

  doc.add_obstacle(Obstacle::Type::kCapsule, at);
  host->frame(1.0 / 60.0);
  const double l0 = doc.scene().obstacles.back().length;
  drag_grip(ResizeHandle::Kind::kCapsuleTop, 30);
  EXPECT_GT(doc.scene().obstacles.back().length, l0 + 0.02);
  EXPECT_EQ(doc.scene().obstacles.back().pose.translation(), at);
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.scene().obstacles.back().length, l0);
}

TEST_F(EditorResize, SaveAsFromUnsavedChangesCarriesOnWithTheQuit) {
  EditorApp& app = host->app();
  app.document().add_obstacle(Obstacle::Type::kSphere, Eigen::Vector3d(0.5, 0, 0.1));
  app.request_quit();
  host->frame(1.0 / 60.0);
  ASSERT_TRUE(app.asking_unsaved());
  EXPECT_FALSE(app.quit());
  app.answer_unsaved("save as");
  host->frame(1.0 / 60.0);
  host->frame(1.0 / 60.0);
  ASSERT_TRUE(app.file_dialog().is_open());
  const std::string path = test::temp_path("editor_save_as/letter_copy.json");
  fs::remove_all(fs::path(path).parent_path());
  fs::create_directories(fs::path(path).parent_path());
  // Typed into the dialog's name field (it has the keyboard), Enter.
  host->frame(1.0 / 60.0, [&] { ImGui::GetIO().AddInputCharactersUTF8(path.c_str()); });
  for (bool down : {true, false})
    host->frame(1.0 / 60.0, [&] { ImGui::GetIO().KeysDown[kKeyEnter] = down; });
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(app.document().dirty());
  EXPECT_TRUE(app.quit()) << "the quit that asked for the save goes on";
}

TEST_F(EditorResize, ACancelledSaveAsDropsThePendingQuit) {
  EditorApp& app = host->app();
  app.document().add_obstacle(Obstacle::Type::kBox, Eigen::Vector3d(0.5, 0, 0.1));
  app.request_quit();
  host->frame(1.0 / 60.0);
  app.answer_unsaved("save as");
  host->frame(1.0 / 60.0);
  ASSERT_TRUE(app.file_dialog().is_open());
  app.file_dialog().close();  // its Cancel button
  host->frame(1.0 / 60.0);
  host->frame(1.0 / 60.0);
  EXPECT_FALSE(app.file_dialog().is_open());
  const std::string path = test::temp_path("editor_save_as_cancelled.json");
  app.use_path("save", path);  // a later save: nothing follows it
  EXPECT_FALSE(app.document().dirty());
  EXPECT_FALSE(app.quit());
}

}  // namespace
}  // namespace isoemp::editor
