#include "file_dialog.h"

#include <algorithm>
#include <filesystem>

#include <imgui.h>
#include <imgui_stdlib.h>

namespace isoemp::editor {
namespace fs = std::filesystem;

void FileDialog::open(const std::string& title, const std::string& purpose,
                      std::vector<std::string> extensions, const std::string& start, bool saving) {
  title_ = title;
  purpose_ = purpose;
  extensions_ = std::move(extensions);
  saving_ = saving;
  std::error_code ec;
  fs::path p = start.empty() ? fs::current_path(ec) : fs::absolute(start, ec);
  if (fs::is_directory(p, ec)) {
    list(p.string());
    name_.clear();
  } else {
    list(p.parent_path().string());
    name_ = p.filename().string();
  }
  open_ = opening_ = true;
}

void FileDialog::list(const std::string& folder) {
  folder_ = fs::path(folder).lexically_normal().string();
  folders_.clear();
  files_.clear();
  std::error_code ec;
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    if (it->is_directory(ec)) {
      folders_.push_back(name);
    } else {
      std::string ext = it->path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
      if (extensions_.empty() ||
          std::find(extensions_.begin(), extensions_.end(), ext) != extensions_.end())
        files_.push_back(name);
    }
  }
  std::sort(folders_.begin(), folders_.end());
  std::sort(files_.begin(), files_.end());
}

std::optional<std::string> FileDialog::draw() {
  if (!open_) return std::nullopt;
  if (opening_) {
    ImGui::OpenPopup(title_.c_str());
    opening_ = false;
  }
  std::optional<std::string> chosen;
  ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
  if (ImGui::BeginPopupModal(title_.c_str(), &open_)) {
    ImGui::TextUnformatted(folder_.c_str());
    if (ImGui::Button("Up")) list(fs::path(folder_).parent_path().string());
    ImGui::SameLine();
    std::string typed = folder_;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::InputText("##folder", &typed, ImGuiInputTextFlags_EnterReturnsTrue)) list(typed);
    const float footer = ImGui::GetFrameHeightWithSpacing() * 2.2f;
    ImGui::BeginChild("entries", ImVec2(0, -footer), true);
    std::string enter;
    for (const std::string& f : folders_) {
      if (ImGui::Selectable((f + "/").c_str(), false, ImGuiSelectableFlags_AllowDoubleClick) &&
          ImGui::IsMouseDoubleClicked(0))
        enter = f;
    }
    for (const std::string& f : files_) {
      if (ImGui::Selectable(f.c_str(), name_ == f, ImGuiSelectableFlags_AllowDoubleClick)) {
        name_ = f;
        if (ImGui::IsMouseDoubleClicked(0)) chosen = (fs::path(folder_) / f).string();
      }
    }
    ImGui::EndChild();
    if (!enter.empty()) list((fs::path(folder_) / enter).string());
    ImGui::SetNextItemWidth(-150);
    const bool typed_enter =
        ImGui::InputText("##name", &name_, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button(saving_ ? "Save" : "Open", ImVec2(70, 0)) || typed_enter) &&
        !name_.empty()) {
      const fs::path p =
          fs::path(name_).is_absolute() ? fs::path(name_) : fs::path(folder_) / name_;
      std::error_code ec;
      if (fs::is_directory(p, ec)) {
        list(p.string());
        name_.clear();
      } else {
        chosen = p.lexically_normal().string();
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(70, 0))) open_ = false;
    if (chosen) open_ = false;
    if (!open_) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  return chosen;
}

}  // namespace isoemp::editor
