#include "undo_history.h"

namespace isoemp::editor {

UndoHistory::UndoHistory(Scene initial, std::size_t limit) : limit_(limit < 2 ? 2 : limit) {
  states_.push_back({std::move(initial), "", "", 0});
}

void UndoHistory::record(const Scene& scene, const std::string& label,
                         const std::string& merge_key) {
  states_.resize(current_ + 1);  // a new edit drops what could have been redone
  if (merging_ && current_ > 0 && !merge_key.empty() && states_[current_].merge_key == merge_key) {
    states_[current_].scene = scene;
    states_[current_].id = next_id_++;
    return;
  }
  states_.push_back({scene, label, merge_key, next_id_++});
  if (states_.size() > limit_) states_.erase(states_.begin());
  current_ = states_.size() - 1;
  merging_ = true;
}

void UndoHistory::end_merge() { merging_ = false; }

std::string UndoHistory::undo_label() const {
  return can_undo() ? states_[current_].label : std::string();
}

std::string UndoHistory::redo_label() const {
  return can_redo() ? states_[current_ + 1].label : std::string();
}

const Scene& UndoHistory::undo() {
  if (can_undo()) --current_;
  merging_ = false;
  return current();
}

const Scene& UndoHistory::redo() {
  if (can_redo()) ++current_;
  merging_ = false;
  return current();
}

}  // namespace isoemp::editor
