#pragma once

#include <optional>
#include <string>
#include <vector>

namespace isoemp::editor {

// A modal file chooser drawn with ImGui (Dear ImGui has none): a folder field, recent
// folders, the folder's sub-folders and the files with the purpose's extensions (or all
// files), and a name field that takes a name, a folder, an absolute path or ~/... as typed
// or pasted (resolve_typed_path); what does not exist is said in the dialog.
class FileDialog {
 public:
  // `purpose` tells the caller what the chosen path is for when it comes back.
  void open(const std::string& title, const std::string& purpose,
            std::vector<std::string> extensions, const std::string& start, bool saving);
  // Draws it while open; returns the chosen path once, with its purpose.
  std::optional<std::string> draw();
  const std::string& purpose() const { return purpose_; }
  bool is_open() const { return open_; }
  void close() {  // what Cancel does; the popup goes with the next draw
    open_ = false;
    closing_ = true;
  }

  // Folders offered under "Recent", newest first (the editor keeps them between sessions).
  void set_recent_folders(std::vector<std::string> folders) { recent_ = std::move(folders); }

  // What tests and scripts look at: the listed folder, its entries, the name field and the
  // last complaint ("" when none).
  const std::string& folder() const { return folder_; }
  const std::vector<std::string>& files() const { return files_; }
  const std::string& name() const { return name_; }
  const std::string& message() const { return message_; }
  // The name field's Open/Save: what typing Enter there does.
  std::optional<std::string> submit(const std::string& typed);
  void list(const std::string& folder);

 private:
  bool open_ = false, opening_ = false, saving_ = false, all_files_ = false, focus_ = false,
       closing_ = false;
  std::string title_, purpose_, folder_, name_, message_;
  std::vector<std::string> extensions_, folders_, files_, recent_;
};

}  // namespace isoemp::editor
