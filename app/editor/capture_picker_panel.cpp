#include "capture_picker_panel.h"

#include <cstdio>
#include <filesystem>
#include <functional>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "capture_picker.h"
#include "click_targets.h"

namespace isoemp::editor {

bool draw_capture_picker(CapturePicker& picker, bool& open, float x, float y) {
  if (!open || !picker.loaded()) return false;
  const CaptureInfo& info = picker.info();
  const bool joints = picker.joints();
  ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Appearing);
  ImGui::SetNextWindowSize(ImVec2(460, 420), ImGuiCond_Appearing);
  const std::string title = std::string(joints ? "Pick a joint" : "Pick markers") + " of " +
                            std::filesystem::path(info.source).filename().string() +
                            "###capture picker";
  bool used = false;
  bool keep = true;
  if (ImGui::Begin(title.c_str(), &keep, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::Text("%zu %s, %d frames at %.4g Hz, %s", info.points.size(),
                joints ? "joints" : "markers", info.frames, info.rate, info.units.c_str());
    ImGui::SetNextItemWidth(-1);
    clickable(ImGui::InputTextWithHint("##filter", "filter: type part of a label or description",
                                       &picker.filter),
              "filter");
    const float footer = ImGui::GetFrameHeightWithSpacing() * 2.3f;
    ImGui::BeginChild("entries", ImVec2(0, -footer), true);
    const std::vector<int> shown = picker.visible();
    if (joints) {
      std::vector<bool> visible(info.points.size(), false);
      for (int i : shown) visible[i] = true;
      const bool filtering = !picker.filter.empty();
      std::function<void(int)> node = [&](int i) {
        const std::vector<int> below = picker.children(i);
        ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow |
                                   ImGuiTreeNodeFlags_SpanAvailWidth |
                                   ImGuiTreeNodeFlags_DefaultOpen;
        if (below.empty()) flags |= ImGuiTreeNodeFlags_Leaf;
        if (picker.chosen(i)) flags |= ImGuiTreeNodeFlags_Selected;
        if (filtering) ImGui::SetNextItemOpen(true);
        const bool expanded = ImGui::TreeNodeEx(info.points[i].c_str(), flags);
        if (clickable(ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen(), info.points[i]))
          picker.toggle(i);
        if (expanded) {
          for (int c : below) {
            if (visible[c]) node(c);
          }
          ImGui::TreePop();
        }
      };
      for (int root : picker.children(-1)) {
        if (visible[root]) node(root);
      }
    } else if (ImGui::BeginTable("markers", 3,
                                 ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      ImGui::TableSetupColumn("label");
      ImGui::TableSetupColumn("valid");
      ImGui::TableSetupColumn("description", ImGuiTableColumnFlags_WidthStretch);
      ImGui::TableHeadersRow();
      for (int i : shown) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        bool on = picker.chosen(i);
        ImGui::PushID(i);
        if (clickable(ImGui::Checkbox(info.points[i].c_str(), &on), info.points[i]))
          picker.toggle(i);
        ImGui::PopID();
        ImGui::TableNextColumn();
        if (i < static_cast<int>(info.valid_fraction.size()))
          ImGui::Text("%5.1f %%", 100.0 * info.valid_fraction[i]);
        ImGui::TableNextColumn();
        if (i < static_cast<int>(info.descriptions.size()))
          ImGui::TextUnformatted(info.descriptions[i].c_str());
      }
      ImGui::EndTable();
    }
    ImGui::EndChild();
    const CapturePicker::Preview& preview = picker.preview();
    if (!preview.error.empty()) {
      ImGui::TextColored(ImVec4(0.8f, 0.3f, 0.2f, 1.0f), "%s", preview.error.c_str());
    } else {
      ImGui::Text("preview: %zu samples, %d filled (magenta in the view)", preview.points.size(),
                  preview.filled_count);
    }
    const size_t n = picker.chosen_labels().size();
    char use[64];
    std::snprintf(use, sizeof use, joints ? "Use" : n > 1 ? "Use (mean of %zu)" : "Use", n);
    ImGui::BeginDisabled(n == 0);
    if (clickable(ImGui::Button((std::string(use) + "###use").c_str(), ImVec2(140, 0)), "Use", use))
      used = true;
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (clickable(ImGui::Button("Cancel", ImVec2(90, 0)), "Cancel")) keep = false;
  }
  ImGui::End();
  if (!keep) open = false;
  return used;
}

}  // namespace isoemp::editor
