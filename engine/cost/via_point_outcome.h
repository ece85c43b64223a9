#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "cost/via_point.h"

namespace isoemp {

class RobotModel;

// Whether the robot passed a via-point: judged on what it executes (the FK path of the joint
// path), not on the adapted trajectory X_W that IK tracks.
struct ViaPointOutcome {
  double time = 0.0;                    // [s] on the search's clock (the via-point's time)
  double delivered_time = 0.0;          // [s] where it falls on the delivered timing
  double miss_m = 0.0;                  // distance of the FK path from the point at its step
  bool met = false;                     // miss_m <= the via-point's tolerance
  std::optional<double> speed_reached;  // [m/s] horizontal, where a speed is asked
};

// The sample index closest to `time` on a clock of step dt, within [0, T - 1].
int via_point_step(double time, double dt, int T);

// Horizontal (x-y) speed of the path X (T x 3, sampled every dt) at step t, by central
// differences (one-sided at the ends).
double horizontal_speed(const Eigen::MatrixXd& X, int t, double dt);

// One outcome per via-point, in order (none for an empty path). fk_path: T x 3 end-effector
// positions of the delivered joint path, sampled every dt on the search's clock; delivered_time:
// where each via-point falls on the delivered timing, one per via-point, from the caller's timing
// (empty: the delivered clock is the search's, and each falls at its own time).
std::vector<ViaPointOutcome> via_point_outcomes(const std::vector<ViaPoint>& via_points,
                                                const Eigen::MatrixXd& fk_path, double dt,
                                                const std::vector<double>& delivered_time);
// The same on the end-effector positions of the joint path q (T x dof) under `model`.
std::vector<ViaPointOutcome> via_point_outcomes(const std::vector<ViaPoint>& via_points,
                                                const RobotModel& model, const Eigen::MatrixXd& q,
                                                double dt,
                                                const std::vector<double>& delivered_time);

}  // namespace isoemp
