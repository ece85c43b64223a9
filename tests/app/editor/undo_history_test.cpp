#include "undo_history.h"

#include <gtest/gtest.h>

namespace isoemp::editor {
namespace {

Scene named(const std::string& name) {
  Scene s;
  s.name = name;
  return s;
}

TEST(UndoHistory, UndoAndRedoWalkThroughTheStates) {
  UndoHistory h(named("a"));
  EXPECT_FALSE(h.can_undo());
  h.record(named("b"), "edit b");
  h.record(named("c"), "edit c");
  EXPECT_EQ(h.undo_label(), "edit c");
  EXPECT_EQ(h.undo().name, "b");
  EXPECT_EQ(h.undo().name, "a");
  EXPECT_FALSE(h.can_undo());
  EXPECT_EQ(h.undo().name, "a");  // nowhere further
  EXPECT_EQ(h.redo_label(), "edit b");
  EXPECT_EQ(h.redo().name, "b");
  EXPECT_EQ(h.redo().name, "c");
  EXPECT_FALSE(h.can_redo());
}

TEST(UndoHistory, ANewEditDropsWhatCouldBeRedone) {
  UndoHistory h(named("a"));
  h.record(named("b"), "b");
  h.undo();
  h.record(named("x"), "x");
  EXPECT_FALSE(h.can_redo());
  EXPECT_EQ(h.current().name, "x");
  EXPECT_EQ(h.undo().name, "a");
}

TEST(UndoHistory, OneDragIsOneStep) {
  UndoHistory h(named("a"));
  for (int i = 0; i < 10; ++i) h.record(named("drag" + std::to_string(i)), "move", "handle");
  EXPECT_EQ(h.current().name, "drag9");
  EXPECT_EQ(h.undo().name, "a");
  h.redo();
  h.end_merge();  // the mouse was let go: the next drag is a new step
  h.record(named("second"), "move", "handle");
  EXPECT_EQ(h.undo().name, "drag9");
}

TEST(UndoHistory, KeepsAtMostItsLimit) {
  UndoHistory h(named("0"), 5);
  for (int i = 1; i <= 20; ++i) h.record(named(std::to_string(i)), "e");
  int steps = 0;
  while (h.can_undo()) {
    h.undo();
    ++steps;
  }
  EXPECT_EQ(steps, 4);
  EXPECT_EQ(h.current().name, "16");
}

}  // namespace
}  // namespace isoemp::editor
