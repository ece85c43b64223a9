#pragma once

#include <memory>
#include <string>
#include <vector>

#include "optim/problem.h"
#include "optim/snapshot.h"
#include "scene/scene.h"

namespace isoemp {

struct RunRecord {
  const Scene& scene;
  const Problem& problem;
  const std::vector<std::shared_ptr<const Snapshot>>& history;  // clean roll-out per update
  const Snapshot& result;  // what the search delivers (IsoempOptimizer::result())
  double seconds = 0.0;
};

// Writes summary.json, joints.csv, trajectory.csv, costs.csv and scene.json into `dir`, each
// atomically (see README "Results"); joints.csv and trajectory.csv hold run.result.
void write_results(const std::string& dir, const RunRecord& run);

// summary.json's text (also what tests compare).
std::string summary_json(const RunRecord& run);

}  // namespace isoemp
