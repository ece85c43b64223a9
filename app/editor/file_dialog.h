#pragma once

#include <optional>
#include <string>
#include <vector>

namespace isoemp::editor {

// A modal file chooser drawn with ImGui (Dear ImGui has none): a path field, the folder's
// sub-folders and the files with the wanted extensions.
class FileDialog {
 public:
  // `purpose` tells the caller what the chosen path is for when it comes back.
  void open(const std::string& title, const std::string& purpose,
            std::vector<std::string> extensions, const std::string& start, bool saving);
  // Draws it while open; returns the chosen path once, with its purpose.
  std::optional<std::string> draw();
  const std::string& purpose() const { return purpose_; }

 private:
  void list(const std::string& folder);

  bool open_ = false, opening_ = false, saving_ = false;
  std::string title_, purpose_, folder_, name_;
  std::vector<std::string> extensions_, folders_, files_;
};

}  // namespace isoemp::editor
