#include "user_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "report/atomic_file.h"

namespace isoemp::editor {
namespace fs = std::filesystem;

UserFiles::UserFiles(std::string dir) : dir_(std::move(dir)) {}

std::string UserFiles::default_dir() {
  if (const char* d = std::getenv("ISOEMP_CONFIG_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CONFIG_HOME"); d && *d) return std::string(d) + "/isoemp";
  if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.config/isoemp";
  return ".isoemp";
}

namespace {

std::vector<std::string> read_list(const std::string& file) {
  std::vector<std::string> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && std::find(out.begin(), out.end(), line) == out.end()) out.push_back(line);
  }
  return out;
}

void push_front(const std::string& file, const std::string& entry) {
  const std::string absolute = fs::absolute(entry).lexically_normal().string();
  std::vector<std::string> list = read_list(file);
  list.erase(std::remove(list.begin(), list.end(), absolute), list.end());
  list.insert(list.begin(), absolute);
  if (list.size() > 10) list.resize(10);
  std::string text;
  for (const std::string& p : list) text += p + "\n";
  try {
    write_file_atomically(file, text);
  } catch (const std::exception&) {
    // A read-only home loses the list, never the scene.
  }
}

}  // namespace

std::vector<std::string> UserFiles::recent() const { return read_list(dir_ + "/recent.txt"); }

void UserFiles::add_recent(const std::string& scene_path) const {
  push_front(dir_ + "/recent.txt", scene_path);
}

std::vector<std::string> UserFiles::recent_folders() const {
  return read_list(dir_ + "/recent_folders.txt");
}

void UserFiles::add_recent_folder(const std::string& folder) const {
  std::string f = fs::absolute(folder).lexically_normal().string();
  if (f.size() > 1 && f.back() == '/') f.pop_back();  // "a/" and "a" are one folder
  push_front(dir_ + "/recent_folders.txt", f);
}

void UserFiles::write_recovery(const Scene& scene, const std::string& original_path) const {
  const std::string file = dir_ + "/recovery.json";
  write_file_atomically(file, scene_to_json(relocated(scene, file)));
  write_file_atomically(dir_ + "/recovery.path", original_path + "\n");
}

std::optional<UserFiles::Recovery> UserFiles::read_recovery() const {
  const std::string file = dir_ + "/recovery.json";
  if (!fs::exists(file)) return std::nullopt;
  Recovery r{load_scene(file), "", ""};
  std::ifstream in(dir_ + "/recovery.path");
  std::getline(in, r.original_path);
  std::error_code ec;
  const auto when = fs::last_write_time(file, ec);
  if (!ec) {
    const auto system =
        std::chrono::system_clock::now() + (when - fs::file_time_type::clock::now());
    const std::time_t t = std::chrono::system_clock::to_time_t(
        std::chrono::time_point_cast<std::chrono::system_clock::duration>(system));
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M", std::localtime(&t));
    r.saved_at = text;
  }
  return r;
}

void UserFiles::clear_recovery() const {
  std::error_code ec;
  fs::remove(dir_ + "/recovery.json", ec);
  fs::remove(dir_ + "/recovery.path", ec);
}

}  // namespace isoemp::editor
