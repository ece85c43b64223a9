#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "optim/problem.h"
#include "scene/scene.h"

namespace isoemp::editor {

// The robot's reachable workspace as the bounding box of its tool point over `samples`
// configurations drawn uniformly within the joint limits (FK), from a fixed seed.
Eigen::AlignedBox3d reachable_workspace(const RobotModel& model, int samples = 4000,
                                        std::uint64_t seed = 1);

// "Place near the robot": the scene with frame D moved (its xyz only) so that the
// demonstration's bounding box, as D places it in W, is centred in the reachable workspace.
Scene placed_near_robot(const Scene& scene, const Problem& problem);

}  // namespace isoemp::editor
