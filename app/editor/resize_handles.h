#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "collision/obstacle.h"

namespace isoemp::editor {

// The grips that resize an obstacle in the view: a sphere's (and a capsule's) radius, a box's
// three half sizes, a capsule's two ends. Each slides on a line through the obstacle's centre.
struct ResizeHandle {
  enum class Kind { kRadius, kBoxX, kBoxY, kBoxZ, kCapsuleTop, kCapsuleBottom };
  Kind kind;
  Eigen::Vector3d position;  // in W
  Eigen::Vector3d axis;      // unit, in W: the grip sits at centre + s * axis, s > 0
};

// `side`: a unit direction in W for radius grips, the camera's right so that they face the
// user. No grips for meshes and planes.
std::vector<ResizeHandle> resize_handles(const Obstacle& obstacle, const Eigen::Vector3d& side);

// The obstacle with that grip dragged to s metres from the centre along its axis: radius s,
// box edge 2 s, capsule length 2 s (both ends move, the centre stays). At least 5 mm.
void resize_obstacle(Obstacle& obstacle, ResizeHandle::Kind kind, double s);

std::string resize_label(ResizeHandle::Kind kind);  // "radius", "size x", "length", ...

}  // namespace isoemp::editor
