#pragma once

#include <optional>

#include <Eigen/Core>

#include "scene/scene.h"

namespace isoemp::editor {

// What the user has picked in the view or a list: frame D, or one obstacle or via-point.
struct Selection {
  enum class Kind { kNone, kFrameD, kObstacle, kViaPoint };
  Kind kind = Kind::kNone;
  int index = -1;  // into the scene's obstacles or via_points

  bool operator==(const Selection& o) const { return kind == o.kind && index == o.index; }
  bool operator!=(const Selection& o) const { return !(*this == o); }
};

// Where the selected thing sits in W (frame D: the initial guess of its origin), or nothing
// (no selection, a plane, an index out of range).
std::optional<Eigen::Vector3d> selection_position(const Scene& scene, const Selection& selection);
// Moves it there; false when it cannot move.
bool move_selection(Scene& scene, const Selection& selection, const Eigen::Vector3d& position);
// A name for undo labels and the status bar ("box 1", "via-point 2", "frame D").
std::string selection_name(const Scene& scene, const Selection& selection);

}  // namespace isoemp::editor
