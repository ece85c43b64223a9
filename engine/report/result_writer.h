#pragma once

#include <memory>
#include <string>
#include <vector>

#include "optim/problem.h"
#include "optim/snapshot.h"
#include "report/delivered_trajectory.h"
#include "scene/scene.h"

namespace isoemp {

// What write_results writes: the scene, its problem, every update's clean roll-out, the
// delivered result and the search's wall time [s].
struct RunRecord {
  const Scene& scene;
  const Problem& problem;
  const std::vector<std::shared_ptr<const Snapshot>>& history;  // clean roll-out per update
  const Snapshot& result;  // what the search delivers (IsoempOptimizer::result())
  double seconds = 0.0;
  // The result on its delivered timing; null: deliver(problem, result) is computed here.
  const DeliveredTrajectory* delivered = nullptr;
};

// Writes summary.json, joints.csv, trajectory.csv, path.csv, costs.csv, joint_trajectory.yaml
// and scene.json into `dir`, each atomically (see docs/commands.md "Results"): joints.csv,
// trajectory.csv and joint_trajectory.yaml hold run.result on its delivered timing, path.csv
// the search's path on the demonstration's clock.
void write_results(const std::string& dir, const RunRecord& run);

// Rewrites the delivered files of a results folder `dir` for a new timing of the same result
// (`isoemp retime`): joints.csv, trajectory.csv, joint_trajectory.yaml, path.csv, scene.json
// (with its timing block) and summary.json (summary_in with samples, dt, timing and limits
// replaced), each atomically; costs.csv is the caller's to copy.
void write_retimed_results(const std::string& dir, const std::string& summary_in,
                           const Scene& scene, const Problem& problem, const Snapshot& result,
                           const DeliveredTrajectory& delivered);

// summary.json's text (also what tests compare).
std::string summary_json(const RunRecord& run);

}  // namespace isoemp
