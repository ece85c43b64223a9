#pragma once

#include <string>

#include <Eigen/Core>

#include "scene/scene.h"

namespace isoemp::editor {

class EditorDocument;

// ImGui fields over a working copy of the document's scene. Each returns whether the user
// changed the value; the copy becomes one undo step when the editor goes out of scope, after
// the caller has applied what the field returned (a choice's index, a list typed as text; a
// drag or typing in one field merges into one step until the field is let go).
class PropertyEditor {
 public:
  explicit PropertyEditor(EditorDocument& document);
  ~PropertyEditor();
  PropertyEditor(const PropertyEditor&) = delete;
  PropertyEditor& operator=(const PropertyEditor&) = delete;
  // The working copy; structural edits (add, delete) go through the document instead, after
  // the fields of a frame.
  isoemp::Scene& scene() { return scene_; }

  bool number(const char* label, double& value, double speed, double min, double max,
              const char* format, const char* tooltip);
  bool integer(const char* label, int& value, int min, int max, const char* tooltip);
  bool vector3(const char* label, Eigen::Vector3d& value, double speed, const char* format,
               const char* tooltip);
  // Angles stored in radians, shown in degrees.
  bool angles3(const char* label, Eigen::Vector3d& radians, const char* tooltip);
  bool check(const char* label, bool& value, const char* tooltip);
  // A drop-down list; scripts click "LABEL/" to open it and "LABEL/ITEM" to choose.
  bool choice(const char* label, int& index, const char* const items[], int count,
              const char* tooltip);
  bool text(const char* label, std::string& value, const char* tooltip);

 private:
  bool done(bool changed, const char* label);

  EditorDocument& document_;
  isoemp::Scene scene_;
  std::string changed_label_, merge_key_;  // the field changed this frame, if one was
  bool drag_ended_ = false;
};

// A "(?)" marker whose hover shows the text, and the same text on the last item's hover.
void help_tooltip(const char* text);

}  // namespace isoemp::editor
