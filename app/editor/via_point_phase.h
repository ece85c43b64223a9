#pragma once

#include <optional>

#include "scene/scene.h"

namespace isoemp::editor {

// The duration of the scene's prepared capture [s] on its own clock (before time_scale), or
// nothing where it cannot be read yet (a capture whose markers are still to be picked).
std::optional<double> capture_duration(const Scene& scene);

// A capture of another duration replaces the one the via-points were placed on: each one
// given by time moves to the same phase (time x to / from); those given by phase stay.
// Returns how many moved.
int keep_via_point_phase(Scene& scene, double from_duration, double to_duration);

}  // namespace isoemp::editor
