#pragma once

#include "delivered_timing.h"
#include "dynamics_playback.h"

namespace isoemp::editor {

class OptimizationSession;
struct SessionView;

// The robot playing the current solution in the view.
struct Playback {
  bool playing = true;
  double time = 0.0;        // [s] into the motion, on the delivered timing
  double speed = 1.0;       // x real time
  bool follow_end = false;  // show the last sample (screenshots)
  bool simulate = false;    // play the Bullet replay instead of the kinematic path
  DynamicsPlayback dynamics;
  DeliveredTiming timing;  // of the view's result
};

struct RunRequests {
  bool export_results = false;
  bool export_screenshot = false;
  bool export_frames = false;
};

// The right panel: run, pause, step and reset; the costs of the latest update; the clean cost
// per update (total and each term) and the IK residual over time (paper Fig. 4), both live;
// the limits badge and each joint's |qd| / limit over time.
void draw_run_panel(OptimizationSession& session, const SessionView& view, Playback& playback,
                    RunRequests& requests);

}  // namespace isoemp::editor
