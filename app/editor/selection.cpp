#include "selection.h"

namespace isoemp::editor {
namespace {

bool in_range(int index, size_t size) { return index >= 0 && index < static_cast<int>(size); }

}  // namespace

std::optional<Eigen::Vector3d> selection_position(const Scene& scene, const Selection& s) {
  switch (s.kind) {
    case Selection::Kind::kFrameD:
      return scene.location.xyz;
    case Selection::Kind::kObstacle:
      if (!in_range(s.index, scene.obstacles.size()) ||
          scene.obstacles[s.index].type == Obstacle::Type::kPlane)
        return std::nullopt;
      return scene.obstacles[s.index].pose.translation();
    case Selection::Kind::kViaPoint:
      if (!in_range(s.index, scene.via_points.size())) return std::nullopt;
      return scene.via_points[s.index].position;
    default:
      return std::nullopt;
  }
}

bool move_selection(Scene& scene, const Selection& s, const Eigen::Vector3d& position) {
  if (!selection_position(scene, s)) return false;
  switch (s.kind) {
    case Selection::Kind::kFrameD:
      scene.location.xyz = position;
      return true;
    case Selection::Kind::kObstacle:
      scene.obstacles[s.index].pose.translation() = position;
      return true;
    case Selection::Kind::kViaPoint:
      scene.via_points[s.index].position = position;
      return true;
    default:
      return false;
  }
}

std::string selection_name(const Scene& scene, const Selection& s) {
  switch (s.kind) {
    case Selection::Kind::kFrameD:
      return "frame D";
    case Selection::Kind::kObstacle:
      if (in_range(s.index, scene.obstacles.size()) && !scene.obstacles[s.index].name.empty())
        return scene.obstacles[s.index].name;
      return "obstacle " + std::to_string(s.index + 1);
    case Selection::Kind::kViaPoint:
      return "via-point " + std::to_string(s.index + 1);
    default:
      return "";
  }
}

}  // namespace isoemp::editor
