#pragma once

#include <memory>
#include <string>
#include <vector>

#include "optim/problem.h"
#include "optim/snapshot.h"
#include "render/headless_picture.h"
#include "report/delivered_trajectory.h"
#include "scene/scene.h"

namespace isoemp {

// What one run writes besides the result files.
struct SceneRunOptions {
  int threads = 0;   // worker threads; <= 0: one per core
  bool png = false;  // final.png
  int frames = 0;    // frame_0000.png ...
  PictureOptions pictures;
  std::vector<OptimizationObserver*> observers;  // e.g. a progress printer
};

// What run_scene hands back: the problem, every update's clean roll-out and the delivered result.
struct SceneRunResult {
  std::shared_ptr<const Problem> problem;
  std::vector<std::shared_ptr<const Snapshot>> history;  // clean roll-out per update
  std::shared_ptr<const Snapshot> result;  // what the search delivered (the files hold it)
  DeliveredTrajectory delivered;           // the result on its delivered timing
  double seconds = 0.0;                    // the search's wall time, as summary.json states it
  int threads = 0;
};

// One run of a scene, the same for `isoemp run` and every job of `isoemp batch`: builds the
// problem, runs the search, writes the results (write_results; summary.json last) and the
// pictures asked for into `out`. Throws Error for an input that cannot be read.
SceneRunResult run_scene(const Scene& scene, const std::string& out,
                         const SceneRunOptions& options);

}  // namespace isoemp
