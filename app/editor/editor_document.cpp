#include "editor_document.h"

#include <filesystem>

#include "common/error.h"
#include "report/atomic_file.h"
#include "via_point_phase.h"

namespace isoemp::editor {

EditorDocument::EditorDocument() : history_(Scene{}) {}

EditorDocument::EditorDocument(Scene scene)
    : history_(std::move(scene)), path_(history_.current().path), has_scene_(true) {}

std::string EditorDocument::title() const {
  if (!has_scene_) return "isoemp editor";
  const std::string file =
      path().empty() ? scene().name : std::filesystem::path(path()).filename().string();
  return file + (dirty() ? "*" : "") + " - isoemp editor";
}

void EditorDocument::replace(Scene scene) {
  path_ = scene.path;
  history_ = UndoHistory(std::move(scene));
  has_scene_ = true;
  selection = {};
  ++revision_;
  saved_id_ = history_.current_id();
}

void EditorDocument::open(const std::string& path) { replace(load_scene(path)); }

void EditorDocument::save() {
  if (path().empty()) throw Error("the scene has no file yet: use Save As");
  save_as(path());
}

void EditorDocument::save_as(const std::string& path) {
  if (!has_scene_) throw Error("no scene to save");
  write_file_atomically(path, scene_to_json(relocated(scene(), path)));
  path_ = path;
  saved_id_ = history_.current_id();
  history_.end_merge();  // a drag after saving is a new, unsaved state
}

void EditorDocument::adopt_recovered(Scene scene, const std::string& original_path) {
  replace(std::move(scene));
  path_ = original_path;
  saved_id_ = ~std::uint64_t{0};  // not saved where it belongs
}

void EditorDocument::edit(const Scene& changed, const std::string& label,
                          const std::string& merge_key) {
  if (!has_scene_) return;
  history_.record(changed, label, merge_key);
  ++revision_;
  clamp_selection();
}

bool EditorDocument::undo() {
  if (!history_.can_undo()) return false;
  history_.undo();
  ++revision_;
  clamp_selection();
  return true;
}

bool EditorDocument::redo() {
  if (!history_.can_redo()) return false;
  history_.redo();
  ++revision_;
  clamp_selection();
  return true;
}

void EditorDocument::clamp_selection() {
  const Scene& s = scene();
  const int count = selection.kind == Selection::Kind::kObstacle
                        ? static_cast<int>(s.obstacles.size())
                        : static_cast<int>(s.via_points.size());
  const bool indexed =
      selection.kind == Selection::Kind::kObstacle || selection.kind == Selection::Kind::kViaPoint;
  if (indexed && (selection.index < 0 || selection.index >= count)) selection = {};
}

int EditorDocument::import_demonstration(const std::string& file, std::optional<double> placed_on) {
  Scene s = scene();
  namespace fs = std::filesystem;
  // Stored relative to the scene file when there is one, as a user would write it.
  std::string stored = fs::absolute(file).lexically_normal().string();
  if (!s.path.empty()) {
    stored = fs::path(stored)
                 .lexically_relative(fs::absolute(s.path).parent_path().lexically_normal())
                 .string();
  }
  s.demonstration.file = stored;
  s.demonstration.options = DemonstrationOptions{};  // the new file's format and markers
  // A lab-frame capture lands where frame D is, not metres away.
  s.demonstration.options.origin = "first";
  int moved = 0;
  if (placed_on && !s.via_points.empty()) {
    const std::optional<double> duration = capture_duration(s);
    moved = duration ? keep_via_point_phase(s, *placed_on, *duration) : -1;
  }
  edit(s, "import demonstration " + fs::path(file).filename().string());
  return moved;
}

void EditorDocument::add_obstacle(Obstacle::Type type, const Eigen::Vector3d& at) {
  Scene s = scene();
  Obstacle o;
  o.type = type;
  o.pose.translation() = at;
  const char* kind = "sphere";
  switch (type) {
    case Obstacle::Type::kBox:
      o.size = Eigen::Vector3d::Constant(0.2);
      kind = "box";
      break;
    case Obstacle::Type::kCapsule:
      o.radius = 0.05;
      o.length = 0.3;
      kind = "capsule";
      break;
    default:
      o.type = Obstacle::Type::kSphere;
      o.radius = 0.1;
  }
  o.name = std::string(kind) + " " + std::to_string(s.obstacles.size() + 1);
  s.obstacles.push_back(o);
  selection = {Selection::Kind::kObstacle, static_cast<int>(s.obstacles.size()) - 1};
  edit(s, "add " + o.name);
}

void EditorDocument::add_via_point(double time, const Eigen::Vector3d& at) {
  Scene s = scene();
  ViaPoint v;
  v.time = time;
  v.position = at;
  s.via_points.push_back(v);
  selection = {Selection::Kind::kViaPoint, static_cast<int>(s.via_points.size()) - 1};
  edit(s, "add via-point");
}

void EditorDocument::delete_selected() {
  Scene s = scene();
  const int i = selection.index;
  if (selection.kind == Selection::Kind::kObstacle && i >= 0 &&
      i < static_cast<int>(s.obstacles.size())) {
    const std::string name = s.obstacles[i].name;
    s.obstacles.erase(s.obstacles.begin() + i);
    selection = {};
    edit(s, "delete " + (name.empty() ? std::string("obstacle") : name));
  } else if (selection.kind == Selection::Kind::kViaPoint && i >= 0 &&
             i < static_cast<int>(s.via_points.size())) {
    s.via_points.erase(s.via_points.begin() + i);
    selection = {};
    edit(s, "delete via-point");
  }
}

}  // namespace isoemp::editor
