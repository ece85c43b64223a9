#include "shipped_assets.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace isoemp::cli {

namespace fs = std::filesystem;

std::string shipped_assets_dir() {
  if (const char* env = std::getenv("ISOEMP_ASSETS"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path dir = exe.parent_path().parent_path() / "share" / "isoemp";
  return fs::is_directory(dir / "scenes", ec) ? dir.lexically_normal().string() : "";
}

std::string shipped_or_given(const std::string& path) {
  std::error_code ec;
  if (path.empty() || fs::exists(path, ec) || fs::path(path).is_absolute()) return path;
  const std::string assets = shipped_assets_dir();
  if (assets.empty()) return path;
  const fs::path shipped = fs::path(assets) / path;
  return fs::is_regular_file(shipped, ec) ? shipped.string() : path;
}

}  // namespace isoemp::cli
