#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace isoemp::editor {

// Every state of the scene the user can go back to. Whole scenes are kept, not diffs: a scene
// is a few kilobytes, and a stored state can never disagree with what was edited.
class UndoHistory {
 public:
  explicit UndoHistory(Scene initial, std::size_t limit = 500);

  // The scene after an edit. An edit whose non-empty `merge_key` equals the previous edit's
  // replaces it, so one drag of a slider or a handle is one step; end_merge() ends a drag.
  void record(const Scene& scene, const std::string& label, const std::string& merge_key = "");
  void end_merge();

  bool can_undo() const { return current_ > 0; }
  bool can_redo() const { return current_ + 1 < states_.size(); }
  // What undo / redo would revert or repeat ("move obstacle box"), "" when nothing.
  std::string undo_label() const;
  std::string redo_label() const;
  // The state after stepping back or forth; the current one when there is nowhere to go.
  const Scene& undo();
  const Scene& redo();
  const Scene& current() const { return states_[current_].scene; }
  // Names the current state: equal ids, equal scenes (a merged edit gets a new id).
  std::uint64_t current_id() const { return states_[current_].id; }

 private:
  struct State {
    Scene scene;
    std::string label;  // the edit that led here
    std::string merge_key;
    std::uint64_t id = 0;
  };
  std::uint64_t next_id_ = 1;
  std::vector<State> states_;
  std::size_t current_ = 0;
  std::size_t limit_;
  bool merging_ = true;
};

}  // namespace isoemp::editor
