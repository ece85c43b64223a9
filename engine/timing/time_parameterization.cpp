#include "timing/time_parameterization.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"

namespace isoemp {

TimeParameterization::TimeParameterization(Eigen::VectorXd s, Eigen::VectorXd x)
    : s_(std::move(s)), x_(std::move(x)), t_(s_.size()) {
  if (t_.size() == 0) return;
  t_[0] = 0.0;
  for (Eigen::Index i = 0; i + 1 < s_.size(); ++i) {
    const double v = std::sqrt(std::max(x_[i], 0.0)) + std::sqrt(std::max(x_[i + 1], 0.0));
    if (!(v > 0.0)) {
      throw Error("timing: the path stalls at s = " + std::to_string(s_[i]) +
                  " s (at rest at two grid points in a row)");
    }
    t_[i + 1] = t_[i] + 2.0 * (s_[i + 1] - s_[i]) / v;
  }
}

TimeParameterization TimeParameterization::identity(double s0, double s1) {
  Eigen::VectorXd s(2), x(2);
  s << s0, s1;
  x << 1.0, 1.0;
  if (s1 <= s0) {
    TimeParameterization p;
    p.s_ = s.head(1);
    p.x_ = x.head(1);
    p.t_ = Eigen::VectorXd::Zero(1);
    return p;
  }
  return TimeParameterization(s, x);
}

TimeParameterization TimeParameterization::slowed(double factor) const {
  TimeParameterization p = *this;
  p.t_ *= factor;
  p.x_ /= factor * factor;
  return p;
}

double TimeParameterization::path_time(double t) const {
  if (t_.size() < 2) return s_.size() ? s_[0] : 0.0;
  t = std::clamp(t, 0.0, duration());
  const Eigen::Index N = t_.size() - 1;
  const Eigen::Index i = std::min<Eigen::Index>(
      std::upper_bound(t_.data(), t_.data() + N + 1, t) - t_.data() - 1, N - 1);
  const double tau = t - t_[i];
  const double ds = s_[i + 1] - s_[i];
  const double u = (x_[i + 1] - x_[i]) / (2.0 * ds);
  const double s = s_[i] + std::sqrt(std::max(x_[i], 0.0)) * tau + 0.5 * u * tau * tau;
  return std::clamp(s, s_[i], s_[i + 1]);
}

double TimeParameterization::delivered_time(double s) const {
  if (t_.size() < 2) return 0.0;
  const Eigen::Index N = s_.size() - 1;
  s = std::clamp(s, s_[0], s_[N]);
  const Eigen::Index i = std::min<Eigen::Index>(
      std::upper_bound(s_.data(), s_.data() + N + 1, s) - s_.data() - 1, N - 1);
  const double d = s - s_[i];
  const double u = (x_[i + 1] - x_[i]) / (2.0 * (s_[i + 1] - s_[i]));
  const double v0 = std::sqrt(std::max(x_[i], 0.0));
  const double v = std::sqrt(std::max(x_[i] + 2.0 * u * d, 0.0));
  return v0 + v > 0.0 ? t_[i] + 2.0 * d / (v0 + v) : t_[i];
}

double TimeParameterization::pace(double t) const {
  if (t_.size() < 2) return 0.0;
  t = std::clamp(t, 0.0, duration());
  const Eigen::Index N = t_.size() - 1;
  const Eigen::Index i = std::min<Eigen::Index>(
      std::upper_bound(t_.data(), t_.data() + N + 1, t) - t_.data() - 1, N - 1);
  const double u = (x_[i + 1] - x_[i]) / (2.0 * (s_[i + 1] - s_[i]));
  return std::max(std::sqrt(std::max(x_[i], 0.0)) + u * (t - t_[i]), 0.0);  // >= 0 in rounding
}

}  // namespace isoemp
