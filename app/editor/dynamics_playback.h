#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "timing/retiming.h"

namespace isoemp {
struct Problem;
struct Snapshot;
}  // namespace isoemp

namespace isoemp::editor {

// The run panel's "Simulate": the latest solution replayed in Bullet (as `isoemp check`),
// as a snapshot whose q is the simulated one, and the end-effector path it executed.
struct DynamicsPlayback {
  const Snapshot* source = nullptr;  // the snapshot it was computed for
  std::shared_ptr<const Snapshot> simulated;
  std::vector<Eigen::Vector3d> executed;
  std::string summary;  // the dynamics line, or why there is none
};

// Recomputes when `latest` is not the source any more; cheap otherwise. The replay runs on the
// delivered timing (`timing`: latest's path retimed), and each path sample of the simulated
// snapshot is Bullet's pose at that sample's delivered time.
void update_dynamics_playback(const Problem& problem, const std::shared_ptr<const Snapshot>& latest,
                              const Retiming& timing, DynamicsPlayback& playback);

}  // namespace isoemp::editor
