#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace isoemp::editor {

// What the editor keeps for its user between sessions, in one folder: $ISOEMP_CONFIG_DIR,
// else $XDG_CONFIG_HOME/isoemp, else ~/.config/isoemp.
class UserFiles {
 public:
  explicit UserFiles(std::string dir = default_dir());
  static std::string default_dir();
  const std::string& dir() const { return dir_; }

  // Scenes opened or saved, newest first, at most 10 (recent.txt).
  std::vector<std::string> recent() const;
  void add_recent(const std::string& scene_path) const;
  // Folders files were chosen in by the file dialog, newest first, at most 10
  // (recent_folders.txt).
  std::vector<std::string> recent_folders() const;
  void add_recent_folder(const std::string& folder) const;

  // The autosave of an unsaved scene (recovery.json, and recovery.path naming where the scene
  // belongs). It stays when the editor crashes and is offered on the next start.
  struct Recovery {
    Scene scene;
    std::string original_path;  // "" for a scene never saved
    std::string saved_at;       // local time, for the offer
  };
  void write_recovery(const Scene& scene, const std::string& original_path) const;
  // Nothing when there is none; throws Error when it cannot be read.
  std::optional<Recovery> read_recovery() const;
  void clear_recovery() const;

 private:
  std::string dir_;
};

}  // namespace isoemp::editor
