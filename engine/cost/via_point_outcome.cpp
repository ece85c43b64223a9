#include "cost/via_point_outcome.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "kinematics/forward_kinematics.h"

namespace isoemp {

int via_point_step(double time, double dt, int T) {
  const int t = static_cast<int>(std::lround(time / dt));
  return std::clamp(t, 0, T - 1);
}

double horizontal_speed(const Eigen::MatrixXd& X, int t, double dt) {
  const int T = static_cast<int>(X.rows());
  const int a = std::max(t - 1, 0);
  const int b = std::min(t + 1, T - 1);
  if (b == a) return 0.0;
  const Eigen::Vector2d v = (X.row(b).head<2>() - X.row(a).head<2>()).transpose() / ((b - a) * dt);
  return v.norm();
}

std::vector<ViaPointOutcome> via_point_outcomes(const std::vector<ViaPoint>& via_points,
                                                const Eigen::MatrixXd& fk_path, double dt,
                                                const std::vector<double>& delivered_time) {
  assert(delivered_time.empty() || delivered_time.size() == via_points.size());
  const int T = static_cast<int>(fk_path.rows());
  std::vector<ViaPointOutcome> out;
  if (T == 0) return out;  // no path (a snapshot without one): nothing to judge
  out.reserve(via_points.size());
  for (size_t i = 0; i < via_points.size(); ++i) {
    const ViaPoint& via = via_points[i];
    const int t = via_point_step(via.time, dt, T);
    ViaPointOutcome o;
    o.time = via.time;
    o.delivered_time = delivered_time.empty() ? via.time : delivered_time[i];
    o.miss_m = (fk_path.row(t).transpose() - via.position).norm();
    o.met = o.miss_m <= via.tolerance;
    if (via.speed) o.speed_reached = horizontal_speed(fk_path, t, dt);
    out.push_back(o);
  }
  return out;
}

std::vector<ViaPointOutcome> via_point_outcomes(const std::vector<ViaPoint>& via_points,
                                                const RobotModel& model, const Eigen::MatrixXd& q,
                                                double dt,
                                                const std::vector<double>& delivered_time) {
  Eigen::MatrixXd fk(q.rows(), 3);
  KinematicsWorkspace ws(model);
  for (Eigen::Index t = 0; t < q.rows(); ++t) {
    forward_kinematics(model, q.row(t).transpose(), ws);
    fk.row(t) = ws.end.translation().transpose();
  }
  return via_point_outcomes(via_points, fk, dt, delivered_time);
}

}  // namespace isoemp
