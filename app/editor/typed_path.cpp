#include "typed_path.h"

#include <cstdlib>
#include <filesystem>

namespace isoemp::editor {
namespace fs = std::filesystem;

std::string expand_home(const std::string& path) {
  const char* home = std::getenv("HOME");
  if (!home || !*home || path.empty() || path[0] != '~') return path;
  if (path.size() == 1) return home;
  if (path[1] == '/') return std::string(home) + path.substr(1);
  return path;  // ~user: not ours to guess
}

TypedPath resolve_typed_path(const std::string& folder, const std::string& typed, bool saving) {
  // A paste may carry the line's end or spaces around it.
  const auto b = typed.find_first_not_of(" \t\r\n"), e = typed.find_last_not_of(" \t\r\n");
  const std::string text = b == std::string::npos ? "" : expand_home(typed.substr(b, e - b + 1));
  TypedPath out;
  std::error_code ec;
  fs::path p = fs::path(text).is_absolute() ? fs::path(text) : fs::path(folder) / text;
  p = fs::absolute(p, ec).lexically_normal();
  std::string s = p.string();
  if (s.size() > 1 && s.back() == '/') s.pop_back();  // "folder/" names the folder
  out.path = s;
  if (text.empty()) {
    out.message = "type a file name or a path";
  } else if (fs::is_directory(s, ec)) {
    out.kind = TypedPath::Kind::kFolder;
  } else if (fs::exists(s, ec)) {
    out.kind = TypedPath::Kind::kFile;
  } else if (saving && fs::is_directory(fs::path(s).parent_path(), ec)) {
    out.kind = TypedPath::Kind::kFile;  // a new file
  } else if (saving) {
    out.message = "no such folder: " + fs::path(s).parent_path().string();
  } else {
    out.message = "no such file or folder: " + s;
  }
  return out;
}

}  // namespace isoemp::editor
