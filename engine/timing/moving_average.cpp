#include "timing/moving_average.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace isoemp {

TimeParameterization moving_average(const TimeParameterization& clock, double begin, double end,
                                    double tau, double step) {
  const double t_begin = clock.delivered_time(begin);
  const double motion = clock.delivered_time(end) - t_begin;
  const int M = std::max(1, static_cast<int>(std::ceil(tau / step - 1e-9)));  // steps per window
  const double h = tau / M;
  const int K = static_cast<int>(std::ceil((motion + tau) / h - 1e-9));  // averaged: 0..K
  // s at t_begin + (k - M) h, held at begin before the motion and at end after it.
  std::vector<double> s(K + M + 1);
  for (int k = 0; k <= K + M; ++k) {
    const double t = t_begin + (k - M) * h;
    s[k] = t <= t_begin ? begin : std::clamp(clock.path_time(t), begin, end);
  }
  // The average's pace is exact, (s(t) - s(t - tau)) / tau; its position the trapezoids of
  // that pace (what the clock's own steps, 2 ds / (v_k + v_k+1), take back to h), scaled to
  // end exactly where it ends.
  Eigen::VectorXd v(K + 1), p(K + 1);
  for (int k = 0; k <= K; ++k) v[k] = std::max((s[k + M] - s[k]) / tau, 0.0);
  p[0] = 0.0;
  for (int k = 1; k <= K; ++k) p[k] = p[k - 1] + 0.5 * h * (v[k - 1] + v[k]);
  const double scale = p[K] > 0.0 ? (end - begin) / p[K] : 0.0;
  const Eigen::VectorXd& grid = clock.grid();
  const Eigen::Index before =
      std::lower_bound(grid.data(), grid.data() + grid.size(), begin) - grid.data();
  const Eigen::Index after =
      grid.data() + grid.size() - std::upper_bound(grid.data(), grid.data() + grid.size(), end);
  Eigen::VectorXd out_s(before + K + 1 + after), out_x(before + K + 1 + after);
  out_s.head(before) = grid.head(before);
  out_x.head(before) = clock.x().head(before);
  for (int k = 0; k <= K; ++k) {
    out_s[before + k] = k == K ? end : begin + scale * p[k];
    out_x[before + k] = scale * scale * v[k] * v[k];
  }
  out_s.tail(after) = grid.tail(after);
  out_x.tail(after) = clock.x().tail(after);
  return TimeParameterization(out_s, out_x);
}

}  // namespace isoemp
