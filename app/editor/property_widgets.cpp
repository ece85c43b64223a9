#include "property_widgets.h"

#include <cmath>
#include <map>

#include <imgui.h>
#include <imgui_internal.h>
#include <imgui_stdlib.h>

#include "click_targets.h"
#include "editor_document.h"

namespace isoemp::editor {

void help_tooltip(const char* text) {
  if (!text || !*text) return;
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

PropertyEditor::PropertyEditor(EditorDocument& document)
    : document_(document), scene_(document.scene()) {}

PropertyEditor::~PropertyEditor() {
  if (!changed_label_.empty()) document_.edit(scene_, "edit " + changed_label_, merge_key_);
  if (drag_ended_) document_.end_drag();
}

bool PropertyEditor::done(bool changed, const char* label) {
  if (changed) {
    changed_label_ = label;
    merge_key_ = std::to_string(ImGui::GetID(label)) + label;
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) drag_ended_ = true;
  return changed;
}

bool PropertyEditor::number(const char* label, double& value, double speed, double min, double max,
                            const char* format, const char* tooltip) {
  const bool changed =
      ImGui::DragScalar(label, ImGuiDataType_Double, &value, static_cast<float>(speed), &min, &max,
                        format, ImGuiSliderFlags_AlwaysClamp);
  help_tooltip(tooltip);
  return done(changed, label);
}

bool PropertyEditor::integer(const char* label, int& value, int min, int max, const char* tooltip) {
  const bool changed =
      ImGui::DragInt(label, &value, 0.2f, min, max, "%d", ImGuiSliderFlags_AlwaysClamp);
  help_tooltip(tooltip);
  return done(changed, label);
}

bool PropertyEditor::vector3(const char* label, Eigen::Vector3d& value, double speed,
                             const char* format, const char* tooltip) {
  const bool changed = ImGui::DragScalarN(label, ImGuiDataType_Double, value.data(), 3,
                                          static_cast<float>(speed), nullptr, nullptr, format);
  help_tooltip(tooltip);
  return done(changed, label);
}

bool PropertyEditor::angles3(const char* label, Eigen::Vector3d& radians, const char* tooltip) {
  Eigen::Vector3d degrees = radians * (180.0 / M_PI);
  const bool changed = ImGui::DragScalarN(label, ImGuiDataType_Double, degrees.data(), 3, 0.5f,
                                          nullptr, nullptr, "%.1f deg");
  if (changed) radians = degrees * (M_PI / 180.0);
  help_tooltip(tooltip);
  return done(changed, label);
}

bool PropertyEditor::check(const char* label, bool& value, const char* tooltip) {
  const bool changed = ImGui::Checkbox(label, &value);
  help_tooltip(tooltip);
  return done(changed, label);
}

bool PropertyEditor::choice(const char* label, int& index, const char* const items[], int count,
                            const char* tooltip) {
  const std::string path = std::string(label, ImGui::FindRenderedTextEnd(label)) + "/";
  bool changed = false;
  if (clickable_combo(label, index >= 0 && index < count ? items[index] : "", path)) {
    for (int i = 0; i < count; ++i) {
      if (clickable(ImGui::Selectable(items[i], i == index), path + items[i]) && i != index) {
        index = i;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  help_tooltip(tooltip);
  return done(changed, label);
}

bool PropertyEditor::text(const char* label, std::string& value, const char* tooltip) {
  // Typed into a buffer and taken when the field is left: a half-typed path is not a scene.
  static std::map<ImGuiID, std::string> typing;
  const ImGuiID id = ImGui::GetID(label);
  auto it = typing.find(id);
  if (it == typing.end()) it = typing.emplace(id, value).first;
  ImGui::InputText(label, &it->second);
  help_tooltip(tooltip);
  const bool changed = ImGui::IsItemDeactivatedAfterEdit() && it->second != value;
  if (changed) value = it->second;
  if (!ImGui::IsItemActive()) typing.erase(id);
  if (changed) changed_label_ = label, merge_key_.clear();
  return changed;
}

}  // namespace isoemp::editor
