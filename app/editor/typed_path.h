#pragma once

#include <string>

namespace isoemp::editor {

// What the file dialog's name field means, typed or pasted, seen from the listed `folder`:
// an absolute path (or ~/...) as is, anything else inside the folder.
struct TypedPath {
  enum class Kind {
    kFolder,   // an existing folder: the dialog lists it
    kFile,     // an existing file (or, saving, a new file in an existing folder): chosen
    kMissing,  // nothing there: `message` says what is missing
  };
  Kind kind = Kind::kMissing;
  std::string path;     // absolute, normalised
  std::string message;  // kMissing: "no such file or folder: ..."
};

TypedPath resolve_typed_path(const std::string& folder, const std::string& typed, bool saving);

// `~` and `~/...` with $HOME; anything else unchanged.
std::string expand_home(const std::string& path);

}  // namespace isoemp::editor
