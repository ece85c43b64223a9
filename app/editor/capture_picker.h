#pragma once

#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "demonstration/capture_info.h"
#include "scene/scene.h"

namespace isoemp::editor {

// The marker or joint picker of a capture: the file's listing (the same as `isoemp import
// --list`), a filter, the entries chosen, and a preview of the chosen path placed at frame D.
// Plain data: the panel draws it, tests drive it.
class CapturePicker {
 public:
  // Lists `file` (C3D, TRC: markers; BVH: joints) and takes the scene's choice as the current
  // one. Throws Error (a file that cannot be read) leaving the picker as it was.
  void load(const Scene& scene);
  bool loaded() const { return !info_.source.empty(); }
  void close() { info_ = {}; }
  const CaptureInfo& info() const { return info_; }
  bool joints() const { return info_.format == "bvh"; }
  // The file as the scene names it, and whether the scene's demonstration still is that file.
  const std::string& file() const { return file_; }

  // Entries whose label or description contains the filter (case ignored). For joints, an
  // entry also shows when one below it matches, so that the tree stays a tree.
  std::vector<int> visible() const;
  std::vector<int> children(int joint) const;  // BVH: the joints directly under `joint` (-1: roots)

  // Markers: any number (their mean); joints: one.
  void toggle(int entry);
  void choose_labels(const std::vector<std::string>& labels);  // throws Error for an unknown one
  bool chosen(int entry) const { return chosen_.count(entry) > 0; }
  std::vector<std::string> chosen_labels() const;

  // The scene with the choice applied (markers or joint), to be recorded as one undo step.
  Scene applied(const Scene& scene) const;

  // The chosen path as the search would see it, in W through the scene's frame D: points and
  // whether each sample was filled by interpolation (invalid in the file). `error` says why
  // there is none (nothing chosen, a gap too long, ...). Recomputed when the choice changes.
  struct Preview {
    std::vector<Eigen::Vector3d> points;
    std::vector<bool> filled;
    int filled_count = 0;
    std::string error;
  };
  const Preview& preview() const { return preview_; }
  int revision() const { return revision_; }  // counts choices, for views that cache

  std::string filter;

 private:
  void update_preview();

  Scene scene_;  // what the preview is placed by
  std::string file_;
  CaptureInfo info_;
  std::set<int> chosen_;
  Preview preview_;
  int revision_ = 0;
};

// Whether a capture file should open the picker when dropped: several markers, or a BVH.
bool needs_picker(const CaptureInfo& info);

}  // namespace isoemp::editor
