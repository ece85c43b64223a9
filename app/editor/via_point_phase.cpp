#include "via_point_phase.h"

#include <cmath>

#include "demonstration/demonstration_loader.h"

namespace isoemp::editor {

std::optional<double> capture_duration(const Scene& scene) {
  if (scene.demonstration.file.empty()) return std::nullopt;
  try {
    return load_demonstration(scene.resolve(scene.demonstration.file), scene.demonstration.options)
        .duration();
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

int keep_via_point_phase(Scene& scene, double from_duration, double to_duration) {
  if (!(from_duration > 0.0) || !(to_duration > 0.0) ||
      std::abs(to_duration - from_duration) <= 1e-9 * from_duration) {
    return 0;
  }
  int moved = 0;
  for (ViaPoint& via : scene.via_points) {
    if (via.phase) continue;
    via.time *= to_duration / from_duration;
    ++moved;
  }
  return moved;
}

}  // namespace isoemp::editor
