#pragma once

#include <Eigen/Core>

namespace isoemp {

// The clock of a profile x_i = s'(s_i)^2 on a grid s_0 < ... < s_N: between two points the
// path accelerates uniformly (u_i = (x_i+1 - x_i) / (2 ds)), so it takes
// 2 ds / (sqrt(x_i) + sqrt(x_i+1)). Maps delivered time t to path time s and back.
class TimeParameterization {
 public:
  TimeParameterization() = default;
  // Throws Error when two neighbours are both at rest (x = 0): the path would stall there.
  TimeParameterization(Eigen::VectorXd s, Eigen::VectorXd x);
  // The identity clock over [s0, s1]: the path played at its own pace.
  static TimeParameterization identity(double s0, double s1);

  // The same path played `factor` times slower (t * factor, s' / factor).
  TimeParameterization slowed(double factor) const;

  double duration() const { return t_.size() ? t_[t_.size() - 1] : 0.0; }
  const Eigen::VectorXd& grid() const { return s_; }
  const Eigen::VectorXd& times() const { return t_; }  // t at the grid points
  const Eigen::VectorXd& x() const { return x_; }
  // The path time s at delivered time t (clamped to [0, duration]).
  double path_time(double t) const;
  // The delivered time at path time s (clamped to the grid).
  double delivered_time(double s) const;
  // s' at delivered time t: the pace relative to the path's own clock.
  double pace(double t) const;

 private:
  Eigen::VectorXd s_, x_, t_;
};

}  // namespace isoemp
