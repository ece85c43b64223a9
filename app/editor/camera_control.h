#pragma once

#include <Eigen/Geometry>

#include "render/orbit_camera.h"

namespace isoemp::editor {

// Mouse gestures on the orbit camera, in pixels of a view `height` pixels tall.
void orbit(OrbitCamera& camera, double dx, double dy);
void pan(OrbitCamera& camera, double dx, double dy, int height);  // the target follows the mouse
void zoom(OrbitCamera& camera, double wheel_steps);               // > 0: closer

enum class ViewPreset { kTop, kFront, kSide };
// Top: looking down -z. Front: from +x, looking along -x. Side: from -y, looking along +y.
// Target and distance are kept.
OrbitCamera preset_view(const OrbitCamera& camera, ViewPreset preset);

}  // namespace isoemp::editor
