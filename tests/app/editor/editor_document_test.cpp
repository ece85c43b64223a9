#include "editor_document.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "common/error.h"
#include "support/test_paths.h"

namespace isoemp::editor {
namespace {

namespace fs = std::filesystem;

TEST(EditorDocument, AddMoveDeleteAndUndoEachOne) {
  EditorDocument doc;
  doc.open(test::asset("scenes/letter_a_planar3r.json"));
  EXPECT_FALSE(doc.dirty());
  const size_t obstacles = doc.scene().obstacles.size();

  doc.add_obstacle(Obstacle::Type::kBox, Eigen::Vector3d(1, 2, 3));
  ASSERT_EQ(doc.scene().obstacles.size(), obstacles + 1);
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.selection.kind, Selection::Kind::kObstacle);
  EXPECT_EQ(doc.scene().obstacles.back().pose.translation(), Eigen::Vector3d(1, 2, 3));

  Scene moved = doc.scene();
  ASSERT_TRUE(move_selection(moved, doc.selection, Eigen::Vector3d(0.5, 0, 0)));
  doc.edit(moved, "move box");
  EXPECT_EQ(*selection_position(doc.scene(), doc.selection), Eigen::Vector3d(0.5, 0, 0));

  doc.add_via_point(0.5, Eigen::Vector3d(0.1, 0.2, 0.3));
  ASSERT_EQ(doc.scene().via_points.size(), 1u);
  doc.delete_selected();
  EXPECT_TRUE(doc.scene().via_points.empty());
  EXPECT_EQ(doc.selection.kind, Selection::Kind::kNone);

  EXPECT_TRUE(doc.undo());  // the via-point is back
  EXPECT_EQ(doc.scene().via_points.size(), 1u);
  EXPECT_TRUE(doc.undo());  // and gone: no via-point was ever added
  EXPECT_TRUE(doc.scene().via_points.empty());
  EXPECT_TRUE(doc.undo());  // the box at its first place
  EXPECT_EQ(doc.scene().obstacles.back().pose.translation(), Eigen::Vector3d(1, 2, 3));
  doc.selection = {Selection::Kind::kObstacle, static_cast<int>(obstacles)};
  EXPECT_TRUE(doc.undo());  // no box: the selection cannot point at it
  EXPECT_EQ(doc.scene().obstacles.size(), obstacles);
  EXPECT_EQ(doc.selection.kind, Selection::Kind::kNone);
  EXPECT_FALSE(doc.dirty());  // back where the file was
  EXPECT_TRUE(doc.redo());
  EXPECT_EQ(doc.scene().obstacles.size(), obstacles + 1);
}

TEST(EditorDocument, SaveAsElsewhereKeepsTheFilesItPointsAt) {
  EditorDocument doc;
  doc.open(test::asset("scenes/golf_lwr4.json"));
  Scene s = doc.scene();
  s.weights.v1 = 7.5;
  doc.edit(s, "edit v1");
  const std::string out = test::temp_path("editor_save/sub/golf.json");
  doc.save_as(out);
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(doc.path(), out);

  const Scene saved = load_scene(out);
  EXPECT_EQ(saved.weights.v1, 7.5);
  EXPECT_EQ(fs::canonical(saved.resolve(saved.robot.urdf)),
            fs::canonical(test::asset("robots/lwr4.urdf")));
  EXPECT_EQ(fs::canonical(saved.resolve(saved.demonstration.file)),
            fs::canonical(test::asset("demos/golf_swing.csv")));
  // The round trip: what was saved reads back to the same scene.
  EXPECT_EQ(scene_to_json(relocated(saved, out)), scene_to_json(relocated(doc.scene(), out)));
}

TEST(EditorDocument, ImportsADemonstrationRelativeToTheScene) {
  EditorDocument doc;
  doc.open(test::asset("scenes/golf_lwr4.json"));
  doc.import_demonstration(test::asset("demos/letter_a.csv"));
  EXPECT_EQ(doc.scene().demonstration.file, "../demos/letter_a.csv");
  // A capture in lab coordinates lands where frame D is: its first sample at D's origin.
  EXPECT_EQ(doc.scene().demonstration.options.origin, "first");
  EXPECT_TRUE(doc.dirty());
  EXPECT_TRUE(doc.undo());
  EXPECT_EQ(doc.scene().demonstration.file, "../demos/golf_swing.csv");
}

TEST(EditorDocument, ABadFileLeavesTheDocumentAsItWas) {
  EditorDocument doc;
  doc.open(test::asset("scenes/golf_lwr4.json"));
  const std::string bad = test::write_temp_file("bad_scene.json", "{\"robot\": 3}");
  EXPECT_THROW(doc.open(bad), Error);
  EXPECT_EQ(doc.scene().name, "golf_lwr4");
  EXPECT_THROW(doc.save_as("/proc/no/such/dir/x.json"), Error);
}

}  // namespace
}  // namespace isoemp::editor
