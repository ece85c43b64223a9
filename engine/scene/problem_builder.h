#pragma once

#include <memory>

#include "optim/problem.h"
#include "scene/scene.h"

namespace isoemp {

// Loads what the scene points at (URDF, demonstration) and assembles the Problem:
// theta_S0 = fit(scaled X_H), theta_L0 from "location", q0 (zeros clamped when absent).
// Throws Error naming the scene's field for anything inconsistent (e.g. q0's length).
std::shared_ptr<Problem> build_problem(const Scene& scene);

}  // namespace isoemp
