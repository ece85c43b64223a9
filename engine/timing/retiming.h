#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "dynamics/joint_limits.h"
#include "kinematics/robot_model.h"
#include "timing/time_parameterization.h"

namespace isoemp {

// The scene's "timing" block (docs/limits-and-timing.md): how the delivered path is timed.
enum class TimingMode {
  kFollow,   // the demonstrated pace, slowed only where a limit binds
  kFastest,  // time-optimal along the path
  kFixed,    // the demonstrated clock as is (the limits then are the v4 term's)
};
const char* timing_mode_name(TimingMode mode);  // "follow", "fastest", "fixed"

// The timing block's settings: the mode, the delivered rate [Hz], the grid, the torque
// constraints and the fastest mode's pace cap.
struct TimingSettings {
  TimingMode mode = TimingMode::kFollow;
  double rate = 0.0;   // [Hz] of the delivered samples; <= 0: the path's own (1 / dt)
  int grid = 0;        // grid intervals; <= 0: max(1000, 2 (T - 1))
  bool torque = true;  // torque constraints, where the URDF has inertials
  // "fastest" caps the path speed at this multiple of its own pace, so that a pause in the
  // path (no joint moving) takes a short time rather than none.
  double max_pace = 100.0;
  // The most delivered samples; a timing that needs more is an Error (a path slowed to days
  // at a high rate would not fit in memory).
  double max_samples = 1e8;
};

// A joint path retimed (the path-velocity decomposition): the same path q(s), s on the
// path's own clock [s], with the delivered timing t -> s sampled uniformly at the rate.
struct Retiming {
  TimingMode mode = TimingMode::kFollow;
  double dt = 0.0;    // delivered sample step [s]
  Eigen::VectorXd s;  // per delivered sample: its path time [s]
  Eigen::MatrixXd q;  // delivered samples, s.size() x dof
  TimeParameterization clock;
  double duration = 0.0;               // of the motion [s] (the last sample holds its end)
  double demonstrated_duration = 0.0;  // the path's own [s]
  // Of the time-optimal timing without the jerk limit (without one: before the samples).
  double time_optimal_duration = 0.0;
  int grid = 0;  // grid intervals asked (0: not retimed); the knots and refinements add more
  double solve_seconds = 0.0;
  // Per joint, the fraction of the grid where one of its limits binds; and of the pace bound.
  Eigen::VectorXd binding;
  double pace_binding = 0.0;
  bool unchanged = false;  // the path's own samples and clock, bit for bit

  double slowdown() const {
    return demonstrated_duration > 0.0 ? duration / demonstrated_duration : 1.0;
  }
};

// Retimes q (T x dof, step dt) within the limits (with limits.jerk, the time-optimal motion
// averaged over a moving window until the delivered samples keep it: timing/moving_average.h).
// "follow" bounds s' by 1 (the path's own pace), "fastest" by settings.max_pace; "fixed" hands the
// samples back. The delivered samples pass the limits verdict (dynamics/limits_verdict.h). Throws
// Error naming the joint, the limit and the path time where no timing keeps a limit (a gravity
// torque above the effort even at rest).
Retiming retime(const Eigen::MatrixXd& q, double dt, const RobotModel& model,
                const JointLimits& limits, const TimingSettings& settings);

}  // namespace isoemp
