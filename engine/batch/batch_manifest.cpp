#include "batch/batch_manifest.h"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "batch/file_hash.h"
#include "common/error.h"
#include "common/text_file.h"
#include "scene/scene.h"

namespace isoemp {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ordered_json = nlohmann::ordered_json;

// JSON text, its errors as the scene's are (line, column and, for a number overflow such as
// 1e999, the JSON path of the value: found by fuzzing, it ended as an uncaught exception).
template <class Json>
Json parse_json(const std::string& content, const std::string& file) {
  try {
    return Json::parse(content);
  } catch (const nlohmann::json::exception& e) {
    throw Error(json_error_text(file, content, e));
  }
}

std::vector<std::string> split_key(const std::string& key, const std::string& where) {
  std::vector<std::string> parts;
  std::string part;
  std::stringstream s(key);
  while (std::getline(s, part, '.')) {
    if (part.empty()) throw Error(where + ": expected a dotted scene path like weights.v1");
    parts.push_back(part);
  }
  if (parts.empty() || key.back() == '.')
    throw Error(where + ": expected a dotted scene path like weights.v1");
  return parts;
}

bool is_index(const std::string& part) {
  return !part.empty() && std::all_of(part.begin(), part.end(),
                                      [](unsigned char c) { return std::isdigit(c) != 0; });
}

// Keys whose values are files: relative to the manifest, globs allowed.
bool is_file_key(const std::string& key) {
  const std::string last = key.substr(key.rfind('.') + 1);
  return key == "scene" || last == "file" || last == "urdf";
}

bool has_glob(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

std::string sanitized(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool keep =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == '_';
    out += keep ? c : '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  while (!out.empty() && (out.front() == '-' || out.front() == '.')) out.erase(out.begin());
  return out.empty() ? "x" : out;
}

std::string shown_value(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string type_name(const json& v) {
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "true or false";
  if (v.is_null()) return "null";
  return "a value";
}

// Puts `value` at the dotted path: every array index and every value the path passes through
// must exist in the scene; a missing last key (or object) is added and the scene check then
// says whether the scene knows it.
void set_at(json& root, const std::vector<std::string>& parts, const json& value,
            const std::string& where, const std::string& scene_file) {
  json* node = &root;
  std::string so_far;
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const std::string parent = so_far;
    so_far += (so_far.empty() ? "" : ".") + part;
    const bool last = i + 1 == parts.size();
    if (node->is_array()) {
      if (!is_index(part)) {
        throw Error(where + ": " + so_far + ": " + (parent.empty() ? "the top" : parent) +
                    " is a list in " + scene_file + ", expected an index (e.g. " + parent + ".0)");
      }
      const size_t index = std::stoul(part);
      if (index >= node->size()) {
        throw Error(where + ": " + so_far + ": no such entry in " + scene_file + " (" + parent +
                    " has " + std::to_string(node->size()) + ")");
      }
      node = &(*node)[index];
    } else if (node->is_object()) {
      if (!node->contains(part)) {
        if (!last && is_index(parts[i + 1])) {
          throw Error(where + ": " + so_far + ": not in " + scene_file +
                      " (no list there to index)");
        }
        (*node)[part] = last ? value : json::object();
      }
      node = &(*node)[part];
    } else {
      throw Error(where + ": " + so_far + ": " + parent + " is " + type_name(*node) + " in " +
                  scene_file + ", not an object or a list");
    }
  }
  *node = value;
}

struct Varied {
  std::string key;
  std::vector<std::string> parts;
  bool file = false;
  std::vector<json> values;
  std::vector<std::string> shown;
  std::vector<std::string> labels;
};

// File values: globs expanded (sorted), made absolute.
std::vector<std::string> expand_files(const std::string& pattern, const fs::path& dir,
                                      const std::string& where) {
  const std::string full = (dir / pattern).lexically_normal().string();
  if (!has_glob(pattern)) return {fs::absolute(full).lexically_normal().string()};
  glob_t found{};
  const int status = glob(full.c_str(), GLOB_NOSORT, nullptr, &found);
  std::vector<std::string> files;
  if (status == 0) {
    for (size_t i = 0; i < found.gl_pathc; ++i)
      files.push_back(fs::absolute(found.gl_pathv[i]).lexically_normal().string());
  }
  globfree(&found);
  if (files.empty()) throw Error(where + ": \"" + pattern + "\" matches no file");
  std::sort(files.begin(), files.end());
  return files;
}

// Short labels for a key's file values: the stem, with parent folders until unique.
std::vector<std::string> file_labels(const std::vector<std::string>& files) {
  std::vector<std::string> labels(files.size());
  for (int depth = 0; depth < 64; ++depth) {
    for (size_t i = 0; i < files.size(); ++i) {
      fs::path p(files[i]);
      std::string label = p.stem().string();
      fs::path up = p.parent_path();
      for (int d = 0; d < depth && !up.filename().empty(); ++d, up = up.parent_path())
        label = up.filename().string() + "-" + label;
      labels[i] = sanitized(label);
    }
    const std::set<std::string> distinct(labels.begin(), labels.end());
    if (distinct.size() == labels.size()) break;
  }
  return labels;
}

std::string short_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  char buffer[24];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

}  // namespace

std::vector<int> shard_jobs(int job_count, int shard, int shards) {
  std::vector<int> jobs;
  for (int i = shard; i < job_count; i += shards) jobs.push_back(i);
  return jobs;
}

BatchManifest load_batch_manifest(const std::string& path, const BatchOverrides& overrides) {
  BatchManifest m;
  m.path = path;
  const ordered_json root = parse_json<ordered_json>(read_file_text(path, "batch manifest"), path);
  if (!root.is_object())
    throw Error(path + ": expected a JSON object {\"scene\": ..., \"vary\": ...}");
  for (const auto& [key, value] : root.items()) {
    if (key != "scene" && key != "vary" && key != "set" && key != "out" && key != "png" &&
        key != "size") {
      throw Error(path + ": " + key +
                  ": unknown key (expected one of scene, vary, set, out, png, size)");
    }
  }
  const fs::path dir = fs::absolute(path).parent_path().lexically_normal();

  // Where the results go.
  if (overrides.out) {
    m.out = *overrides.out;
  } else if (root.contains("out")) {
    if (!root["out"].is_string() || root["out"].get<std::string>().empty())
      throw Error(path + ": out: expected a folder name (relative to the manifest)");
    m.out = (dir / root["out"].get<std::string>()).lexically_normal().string();
  } else {
    m.out = "results/" + fs::path(path).stem().string();
  }
  if (root.contains("png")) {
    if (!root["png"].is_boolean()) throw Error(path + ": png: expected true or false");
    m.png = root["png"].get<bool>();
  }
  if (root.contains("size")) {
    const json& size = root["size"];
    int w = 0, h = 0;
    char tail = 0;
    if (!size.is_string() ||
        std::sscanf(size.get<std::string>().c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 16 ||
        h < 16 || w > 8192 || h > 8192) {
      throw Error(path + ": size: expected \"WIDTHxHEIGHT\" (16..8192), got " + size.dump());
    }
    m.width = w;
    m.height = h;
  }

  // The varied keys with their values.
  std::vector<Varied> varied;
  if (root.contains("vary")) {
    const ordered_json& vary = root["vary"];
    if (!vary.is_object())
      throw Error(path + ": vary: expected an object {\"scene.path\": [values], ...}");
    for (const auto& [key, list] : vary.items()) {
      const std::string where = path + ": vary.\"" + key + "\"";
      Varied v;
      v.key = key;
      v.parts = split_key(key, where);
      v.file = is_file_key(key);
      if (!list.is_array() || list.empty())
        throw Error(where + ": expected a non-empty list of values");
      std::vector<std::string> files;
      for (const auto& value : list) {
        if (v.file) {
          if (!value.is_string() || value.get<std::string>().empty())
            throw Error(where + ": expected file names (relative to the manifest), got " +
                        value.dump());
          for (const std::string& f : expand_files(value.get<std::string>(), dir, where))
            files.push_back(f);
        } else {
          v.values.push_back(json::parse(value.dump()));
        }
      }
      if (v.file) {
        for (const std::string& f : files) {
          v.values.push_back(f);
          v.shown.push_back(fs::path(f).lexically_relative(dir).string());
        }
        v.labels = file_labels(files);
      } else {
        for (const json& value : v.values) v.shown.push_back(shown_value(value));
      }
      std::set<std::string> seen;
      for (size_t i = 0; i < v.values.size(); ++i) {
        if (!seen.insert(v.values[i].dump()).second)
          throw Error(where + ": the value " + v.shown[i] + " appears twice");
      }
      varied.push_back(std::move(v));
    }
  }
  const auto scene_key =
      std::find_if(varied.begin(), varied.end(), [](const Varied& v) { return v.key == "scene"; });
  if (root.contains("scene") == (scene_key != varied.end())) {
    throw Error(path + ": scene: expected the scene file once, as \"scene\" or as a list in vary");
  }
  if (root.contains("scene") &&
      (!root["scene"].is_string() || root["scene"].get<std::string>().empty()))
    throw Error(path + ": scene: expected a scene file name (relative to the manifest)");

  // Labels per key: "v1-10"; the file values' stems alone.
  std::vector<std::string> key_labels;
  for (const Varied& v : varied) {
    size_t start = v.parts.size() - 1;
    while (start > 0 && is_index(v.parts[start])) --start;
    std::string label;
    for (size_t i = start; i < v.parts.size(); ++i) label += v.parts[i];
    key_labels.push_back(label);
  }
  for (size_t a = 0; a < varied.size(); ++a) {
    const bool clash = std::count(key_labels.begin(), key_labels.end(), key_labels[a]) > 1;
    if (clash) key_labels[a] = varied[a].key;
  }
  for (size_t a = 0; a < varied.size(); ++a) {
    Varied& v = varied[a];
    m.keys.push_back(v.key);
    if (v.file) continue;
    for (const std::string& shown : v.shown)
      v.labels.push_back(sanitized(key_labels[a]) + "-" + sanitized(shown));
  }

  // Fixed overrides for every job.
  std::vector<std::pair<std::vector<std::string>, json>> fixed;
  std::vector<std::string> fixed_keys;
  if (root.contains("set")) {
    const ordered_json& set = root["set"];
    if (!set.is_object()) throw Error(path + ": set: expected an object {\"scene.path\": value}");
    for (const auto& [key, value] : set.items()) {
      const std::string where = path + ": set.\"" + key + "\"";
      if (key == "scene") throw Error(where + ": the scene is given by \"scene\", not set");
      json v = json::parse(value.dump());
      if (is_file_key(key)) {
        if (!v.is_string() || has_glob(v.get<std::string>()))
          throw Error(where + ": expected one file name (relative to the manifest)");
        v = expand_files(v.get<std::string>(), dir, where)[0];
      }
      fixed.emplace_back(split_key(key, where), v);
      fixed_keys.push_back(key);
    }
  }
  if (overrides.updates)
    fixed.emplace_back(std::vector<std::string>{"optimizer", "updates"}, json(*overrides.updates));
  if (overrides.rollouts)
    fixed.emplace_back(std::vector<std::string>{"optimizer", "rollouts"},
                       json(*overrides.rollouts));
  fixed_keys.resize(fixed.size(), "");

  // Every combination, the last key fastest.
  std::size_t count = 1;
  for (const Varied& v : varied) {
    count *= v.values.size();
    if (count > 1000000) throw Error(path + ": vary: more than 1,000,000 combinations");
  }
  std::vector<std::vector<size_t>> picks(count, std::vector<size_t>(varied.size()));
  for (size_t j = 0; j < count; ++j) {
    size_t rest = j;
    for (size_t k = varied.size(); k-- > 0;) {
      picks[j][k] = rest % varied[k].values.size();
      rest /= varied[k].values.size();
    }
  }
  // Names from the labels, made unique in job order.
  const std::string lone_scene =
      root.contains("scene") ? (dir / root["scene"].get<std::string>()).lexically_normal().string()
                             : "";
  std::vector<std::string> names(count);
  std::map<std::string, int> used;
  for (size_t j = 0; j < count; ++j) {
    std::string name;
    for (size_t k = 0; k < varied.size(); ++k)
      name += (name.empty() ? "" : "_") + varied[k].labels[picks[j][k]];
    if (name.empty()) name = sanitized(fs::path(lone_scene).stem().string());
    if (name.size() > 150) name = name.substr(0, 133) + "-" + short_hash(name);
    const int n = ++used[name];
    if (n > 1) name += "-" + std::to_string(n);
    names[j] = name;
  }

  // Each job's scene, built and checked before anything runs.
  std::map<std::string, std::pair<std::string, json>> scenes;  // file -> (shown, parsed)
  std::map<std::string, std::string> hashes;                   // file -> content hash
  const auto base_scene = [&](const std::string& file, const std::string& where) -> const json& {
    auto it = scenes.find(file);
    if (it == scenes.end()) {
      std::ifstream probe(file);
      if (!probe) throw Error(where + ": cannot open scene file " + file);
      json parsed = parse_json<json>(read_file_text(file, "scene file"), file);
      if (!parsed.is_object()) throw Error(file + ": expected a JSON object");
      it = scenes.emplace(file, std::make_pair(file, std::move(parsed))).first;
    }
    return it->second.second;
  };
  const auto hashed = [&](const std::string& file, const std::string& where) {
    auto it = hashes.find(file);
    if (it != hashes.end()) return it->second;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw Error(where + ": no such file " + file);
    return hashes[file] = file_content_hash(file);
  };
  m.jobs.reserve(count);
  for (size_t j = 0; j < count; ++j) {
    BatchJob job;
    job.index = static_cast<int>(j);
    job.name = names[j];
    const std::string label = path + ": job " + std::to_string(j) + " (" + job.name + ")";
    std::string scene_file = lone_scene;
    if (scene_key != varied.end())
      scene_file = scene_key->values[picks[j][scene_key - varied.begin()]].get<std::string>();
    json scene = base_scene(scene_file, label);
    std::string scene_shown = fs::path(scene_file).lexically_relative(dir).string();
    if (scene_shown.rfind("..", 0) == 0) scene_shown = scene_file;  // outside: say where
    for (size_t f = 0; f < fixed.size(); ++f) {
      set_at(scene, fixed[f].first, fixed[f].second,
             label + (fixed_keys[f].empty() ? "" : ": set.\"" + fixed_keys[f] + "\""), scene_shown);
    }
    for (size_t k = 0; k < varied.size(); ++k) {
      job.values.push_back(varied[k].shown[picks[j][k]]);
      if (varied[k].key == "scene") continue;
      set_at(scene, varied[k].parts, varied[k].values[picks[j][k]],
             label + ": vary.\"" + varied[k].key + "\"", scene_shown);
    }
    job.scene = parse_scene(scene.dump(), scene_file, label);

    // The inputs: the scene as run (paths absolute) and what each file holds.
    Scene used = job.scene;
    json files = json::object();
    const auto input = [&](std::string& file, const std::string& field) {
      file = fs::absolute(job.scene.resolve(file)).lexically_normal().string();
      files[file] = hashed(file, label + ": " + field);
    };
    input(used.robot.urdf, "robot.urdf");
    input(used.demonstration.file, "demonstration.file");
    for (size_t o = 0; o < used.obstacles.size(); ++o) {
      if (used.obstacles[o].type == Obstacle::Type::kMesh)
        input(used.obstacles[o].mesh, "obstacles[" + std::to_string(o) + "].file");
    }
    used.path.clear();
    json inputs;
    inputs["scene"] = json::parse(scene_to_json(used));
    inputs["files"] = files;
    inputs["pictures"] =
        m.png ? json(std::to_string(m.width) + "x" + std::to_string(m.height)) : json(false);
    job.inputs = inputs.dump();
    m.jobs.push_back(std::move(job));
  }
  return m;
}

}  // namespace isoemp
