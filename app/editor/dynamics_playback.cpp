#include "dynamics_playback.h"

#include <cmath>

#include "common/error.h"
#include "dynamics/dynamics_replay.h"
#include "optim/problem.h"
#include "optim/snapshot.h"

namespace isoemp::editor {

void update_dynamics_playback(const Problem& problem, const std::shared_ptr<const Snapshot>& latest,
                              const Retiming& timing, DynamicsPlayback& playback) {
  if (!latest || playback.source == latest.get()) return;
  playback = {};
  playback.source = latest.get();
  try {
    const ReplaySettings settings;
    const DynamicsReplay r = replay_dynamics(*problem.model, problem.cost.joint_limits().effort,
                                             timing.q, timing.dt, settings);
    auto simulated = std::make_shared<Snapshot>(*latest);
    for (Eigen::Index t = 0; t < simulated->q.rows(); ++t) {
      const double at = timing.clock.delivered_time(t * problem.dt);
      const Eigen::Index k =
          std::min<Eigen::Index>(std::lround(at * settings.rate), r.q_sim.rows() - 1);
      simulated->q.row(t) = r.q_sim.row(k);
    }
    playback.simulated = simulated;
    for (Eigen::Index k = 0; k < r.executed.rows(); k += 5)
      playback.executed.push_back(r.executed.row(k).transpose());
    playback.summary = replay_line(*problem.model, r);
  } catch (const Error& e) {
    playback.summary = e.what();
  }
}

}  // namespace isoemp::editor
