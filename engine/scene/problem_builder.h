#pragma once

#include <memory>
#include <string>

#include "demonstration/demonstration.h"
#include "optim/problem.h"
#include "scene/scene.h"

namespace isoemp {

// Loads what the scene points at (URDF, demonstration) and assembles the Problem:
// theta_S0 = fit(scaled X_H), theta_L0 from "location", q0 (zeros clamped when absent).
// Throws Error naming the scene's field for anything inconsistent (e.g. q0's length).
std::shared_ptr<Problem> build_problem(const Scene& scene);

// Limits that keep a run's memory bounded (docs/reliability.md "Limits"): Phi is T x N, every
// update keeps its clean roll-out (T rows), and the noisy roll-outs of one update live at once.
constexpr long long kMaxBasisTimesSamples = 10000000;     // 80 MB of Phi
constexpr long long kMaxRolloutsTimesSamples = 10000000;  // per update
constexpr long long kMaxUpdatesTimesSamples = 10000000;   // the history of clean roll-outs
// Throws Error naming `where` and the scene field when a product is above its limit.
void check_problem_size(const std::string& where, long long T, long long basis, long long rollouts,
                        long long updates);
// What build_problem read from disk: the robot and the prepared demonstration, with what they
// were read from (the scene's fields and the files' size and time). The editor keeps one, so
// that an edit of weights, obstacles, via-points or settings rebuilds without reading files.
struct ProblemInputs {
  std::string robot_key, demonstration_key;
  std::shared_ptr<const RobotModel> model;
  std::shared_ptr<const Demonstration> demonstration;
  int robot_reads = 0, demonstration_reads = 0;  // how often the files were read
};
// The same, reusing `inputs` when the robot and the demonstration are as they were read.
std::shared_ptr<Problem> build_problem(const Scene& scene, ProblemInputs& inputs);

}  // namespace isoemp
