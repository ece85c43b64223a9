#include "report/delivered_trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/error.h"

namespace isoemp {

Eigen::MatrixXd at_path_times(const Eigen::MatrixXd& samples, double dt, const Eigen::VectorXd& s) {
  const Eigen::Index T = samples.rows();
  Eigen::MatrixXd out(s.size(), samples.cols());
  for (Eigen::Index k = 0; k < s.size(); ++k) {
    const double f = std::clamp(s[k] / dt, 0.0, static_cast<double>(T - 1));
    const Eigen::Index i = std::min<Eigen::Index>(static_cast<Eigen::Index>(f), T - 1);
    const double w = f - static_cast<double>(i);
    out.row(k) = w > 0.0 ? ((1.0 - w) * samples.row(i) + w * samples.row(i + 1)).eval()
                         : samples.row(i).eval();
  }
  return out;
}

std::string timing_line(const DeliveredTrajectory& d) {
  const Retiming& r = d.timing;
  char text[200];
  std::snprintf(text, sizeof text,
                "timing %s: %.3g s for the demonstrated %.3g s (%.3gx%s), %d samples at %.4g Hz",
                timing_mode_name(r.mode), r.duration, r.demonstrated_duration, r.slowdown(),
                r.unchanged ? ", its own clock" : "", d.samples(), 1.0 / r.dt);
  return text;
}

DeliveredTrajectory deliver(const Problem& problem, const Snapshot& result) {
  DeliveredTrajectory d;
  const JointLimits& limits = problem.cost.joint_limits();
  try {
    d.timing = retime(result.q, problem.dt, *problem.model, limits, problem.timing);
  } catch (const Error& e) {
    d.infeasible = e.what();
    TimingSettings own = problem.timing;
    own.mode = TimingMode::kFixed;
    d.timing = retime(result.q, problem.dt, *problem.model, limits, own);
  }
  if (d.timing.unchanged) {
    d.X_H = problem.X_H;
    d.X_W = result.X_W;
    d.e = result.e;
  } else {
    d.X_H = at_path_times(problem.X_H, problem.dt, d.timing.s);
    d.X_W = at_path_times(result.X_W, problem.dt, d.timing.s);
    d.e = at_path_times(result.e, problem.dt, d.timing.s);
  }
  return d;
}

}  // namespace isoemp
