#pragma once

#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "collision/obstacle.h"
#include "scene/scene.h"
#include "selection.h"
#include "undo_history.h"

namespace isoemp::editor {

// The scene being edited, where it lives on disk, whether it has unsaved changes, what is
// selected, and its undo history: plain data, used by the panels and testable without them.
class EditorDocument {
 public:
  EditorDocument();  // nothing open
  explicit EditorDocument(Scene scene);

  bool has_scene() const { return has_scene_; }
  const Scene& scene() const { return history_.current(); }
  // Where Save writes ("" for a scene never saved). The scene in memory keeps the folder its
  // relative paths are resolved from (scene().path); saving elsewhere rewrites them.
  const std::string& path() const { return path_; }
  bool dirty() const { return history_.current_id() != saved_id_; }
  // Counts every change of the scene (edits, undo, redo, open): observers compare it.
  int revision() const { return revision_; }
  std::string title() const;  // "golf_lwr4.json*"

  // Opens a scene file (throws Error, leaving the document as it was).
  void open(const std::string& path);
  // Saves where it came from, or to a new path (relative file paths follow the move).
  void save();
  void save_as(const std::string& path);
  // A scene recovered from an autosave: it still belongs at `original_path`, and is unsaved.
  void adopt_recovered(Scene scene, const std::string& original_path);

  void edit(const Scene& changed, const std::string& label, const std::string& merge_key = "");
  void end_drag() { history_.end_merge(); }
  bool undo();
  bool redo();
  const UndoHistory& history() const { return history_; }

  // Common edits; each is one undo step.
  // One undo step. With `placed_on` (the duration of the capture the via-points were placed
  // on), via-points given by time move to the same phase of the new capture: returns how many
  // moved, or -1 when the new capture cannot be read yet (its markers still to be picked).
  int import_demonstration(const std::string& file, std::optional<double> placed_on = std::nullopt);
  void add_obstacle(Obstacle::Type type, const Eigen::Vector3d& at);
  void add_via_point(double time, const Eigen::Vector3d& at);
  void delete_selected();

  Selection selection;

 private:
  void replace(Scene scene);
  void clamp_selection();

  UndoHistory history_;
  std::string path_;
  bool has_scene_ = false;
  int revision_ = 0;
  std::uint64_t saved_id_ = 0;  // the history state the file holds
};

}  // namespace isoemp::editor
