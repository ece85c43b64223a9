#include "file_dialog.h"

#include <algorithm>
#include <filesystem>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "click_targets.h"
#include "typed_path.h"

namespace isoemp::editor {
namespace fs = std::filesystem;

void FileDialog::open(const std::string& title, const std::string& purpose,
                      std::vector<std::string> extensions, const std::string& start, bool saving) {
  title_ = title;
  purpose_ = purpose;
  extensions_ = std::move(extensions);
  saving_ = saving;
  all_files_ = false;
  message_.clear();
  std::error_code ec;
  fs::path p = start.empty() ? fs::current_path(ec) : fs::absolute(expand_home(start), ec);
  if (fs::is_directory(p, ec)) {
    list(p.string());
    name_.clear();
  } else {
    list(p.parent_path().string());
    name_ = p.filename().string();
  }
  open_ = opening_ = focus_ = true;
}

void FileDialog::list(const std::string& folder) {
  std::error_code ec;
  const std::string wanted = fs::absolute(expand_home(folder), ec).lexically_normal().string();
  if (!fs::is_directory(wanted, ec)) {
    message_ = "no such folder: " + wanted;
    return;
  }
  message_.clear();
  folder_ = wanted;
  if (folder_.size() > 1 && folder_.back() == '/') folder_.pop_back();
  folders_.clear();
  files_.clear();
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    if (it->is_directory(ec)) {
      folders_.push_back(name);
    } else {
      std::string ext = it->path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
      if (all_files_ || extensions_.empty() ||
          std::find(extensions_.begin(), extensions_.end(), ext) != extensions_.end())
        files_.push_back(name);
    }
  }
  std::sort(folders_.begin(), folders_.end());
  std::sort(files_.begin(), files_.end());
}

std::optional<std::string> FileDialog::submit(const std::string& typed) {
  const TypedPath p = resolve_typed_path(folder_, typed, saving_);
  switch (p.kind) {
    case TypedPath::Kind::kFolder:
      list(p.path);
      name_.clear();
      focus_ = true;  // Enter let go of the field: give it back for the next name
      return std::nullopt;
    case TypedPath::Kind::kFile: {
      // The folder goes to the front of the recent ones.
      const std::string parent = fs::path(p.path).parent_path().string();
      recent_.erase(std::remove(recent_.begin(), recent_.end(), parent), recent_.end());
      recent_.insert(recent_.begin(), parent);
      open_ = false;
      return p.path;
    }
    default:
      message_ = p.message;
      focus_ = true;
      return std::nullopt;
  }
}

std::optional<std::string> FileDialog::draw() {
  if (!open_ && !closing_) return std::nullopt;
  if (opening_) {
    ImGui::OpenPopup(title_.c_str());
    opening_ = false;
  }
  std::optional<std::string> chosen;
  ImGui::SetNextWindowSize(ImVec2(600, 440), ImGuiCond_Appearing);
  const bool closing = closing_;
  closing_ = false;
  if (ImGui::BeginPopupModal(title_.c_str(), closing ? nullptr : &open_)) {
    if (closing) {
      ImGui::CloseCurrentPopup();
      ImGui::EndPopup();
      return std::nullopt;
    }
    if (clickable(ImGui::Button("Up"), "Up")) list(fs::path(folder_).parent_path().string());
    ImGui::SameLine();
    std::string typed = folder_;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::InputText("##folder", &typed,
                         ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll))
      list(typed);
    if (!recent_.empty()) {
      ImGui::SetNextItemWidth(260);
      if (ImGui::BeginCombo("##recent", "Recent folders")) {
        for (const std::string& r : recent_) {
          if (ImGui::Selectable(r.c_str())) list(r);
        }
        ImGui::EndCombo();
      }
      ImGui::SameLine();
    }
    if (!extensions_.empty()) {
      std::string shown;
      for (const std::string& e : extensions_) shown += (shown.empty() ? "*" : " *") + e;
      if (ImGui::Checkbox(("all files (not only " + shown + ")").c_str(), &all_files_))
        list(folder_);
    }
    const float footer = ImGui::GetFrameHeightWithSpacing() * 2.4f;
    ImGui::BeginChild("entries", ImVec2(0, -footer), true);
    std::string enter;
    for (const std::string& f : folders_) {
      if (clickable(
              ImGui::Selectable((f + "/").c_str(), false, ImGuiSelectableFlags_AllowDoubleClick),
              f + "/") &&
          ImGui::IsMouseDoubleClicked(0))
        enter = f;
    }
    for (const std::string& f : files_) {
      if (clickable(ImGui::Selectable(f.c_str(), name_ == f, ImGuiSelectableFlags_AllowDoubleClick),
                    f)) {
        name_ = f;
        if (ImGui::IsMouseDoubleClicked(0)) chosen = submit(f);
      }
    }
    ImGui::EndChild();
    if (!enter.empty()) list((fs::path(folder_) / enter).string());
    if (!message_.empty()) {
      ImGui::TextColored(ImVec4(0.85f, 0.25f, 0.2f, 1.0f), "%s", message_.c_str());
    } else {
      ImGui::TextDisabled("a name, a folder, an absolute path or ~/... (Enter)");
    }
    ImGui::SetNextItemWidth(-160);
    if (focus_) {
      ImGui::SetKeyboardFocusHere();
      focus_ = false;
    }
    const bool typed_enter = ImGui::InputText(
        "##name", &name_, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    ImGui::SameLine();
    const char* verb = saving_ ? "Save" : "Open";
    if ((clickable(ImGui::Button(verb, ImVec2(70, 0)), verb) || typed_enter) && !chosen)
      chosen = submit(name_);
    ImGui::SameLine();
    if (clickable(ImGui::Button("Cancel", ImVec2(70, 0)), "Cancel")) open_ = false;
    if (chosen) open_ = false;
    if (!open_) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  return chosen;
}

}  // namespace isoemp::editor
