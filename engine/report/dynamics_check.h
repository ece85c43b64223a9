#pragma once

#include <string>

#include "dynamics/dynamics_replay.h"

namespace isoemp {

// `isoemp check`: a results folder's joints.csv replayed in Bullet on the robot of its
// scene.json, with the effort limits of its "limits" block; dynamics.csv written atomically
// to `out` (empty: RESULT_DIR/dynamics.csv). Throws Error naming the file or field at fault.
struct DynamicsCheck {
  DynamicsReplay replay;
  std::string line;  // replay_line(...)
  std::string written;
};
// Replays `dir`'s result (see DynamicsCheck) and writes dynamics.csv.
DynamicsCheck check_dynamics(const std::string& dir, const ReplaySettings& settings,
                             const std::string& out = "");

}  // namespace isoemp
