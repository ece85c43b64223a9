#include "timing/path_constraints.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace isoemp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void add_x_bound(const Eigen::VectorXd& bound, const PathConstraints::Row& info,
                 PathConstraints& c) {
  const Eigen::Index k = c.x_bounds.cols();
  c.x_bounds.conservativeResize(c.points(), k + 1);
  c.x_bounds.col(k) = bound;
  c.x_bound_info.push_back(info);
  c.x_max = c.x_max.cwiseMin(bound);
}

// Per joint j with a finite limit, x <= bound(limit_j, |derivative_ij|) at each point where
// that derivative of the path is not zero (none where it is).
template <class Bound>
void add_joint_x_bounds(const Eigen::MatrixXd& derivative, const Eigen::VectorXd& limit,
                        LimitKind kind, Bound&& bound, PathConstraints& c) {
  for (Eigen::Index j = 0; j < limit.size(); ++j) {
    if (!std::isfinite(limit[j])) continue;
    Eigen::VectorXd x(c.points());
    for (int i = 0; i < c.points(); ++i) {
      const double d = std::abs(derivative(i, j));
      x[i] = d > 0.0 ? bound(limit[j], d) : kInf;
    }
    add_x_bound(x, {static_cast<int>(j), kind, limit[j]}, c);
  }
}

Eigen::Index add_rows(PathConstraints& c, int count) {
  const Eigen::Index k = c.a.cols();
  for (Eigen::MatrixXd* m : {&c.a, &c.b, &c.lo, &c.hi})
    m->conservativeResize(c.points(), k + count);
  return k;
}

}  // namespace

const char* limit_kind_name(LimitKind kind) {
  switch (kind) {
    case LimitKind::kVelocity:
      return "velocity";
    case LimitKind::kAcceleration:
      return "acceleration";
    case LimitKind::kTorque:
      return "torque";
    case LimitKind::kPace:
      return "pace";
    case LimitKind::kRest:
      return "rest";
    case LimitKind::kJerk:
      return "jerk";
  }
  return "?";
}

PathGrid path_grid(const JointPathSpline& path, double begin, double end, int N,
                   const Eigen::VectorXd& w) {
  PathGrid g;
  // The knots inside the motion (q'' is linear between them: its peaks are there), when the
  // grid has room for them twice over.
  std::vector<double> knots;
  const double h = path.step();
  const double from = std::max(begin, path.motion_begin()), to = std::min(end, path.motion_end());
  for (long k = std::lround(std::ceil(from / h - 1e-9)); k * h <= to; ++k)
    if (k * h > begin && k * h < end) knots.push_back(k * h);
  if (static_cast<double>(N) < 2.0 * knots.size()) knots.clear();
  N -= static_cast<int>(knots.size());
  // The metric's running integral (trapezoids) on the spline's pieces, each cut in four or
  // more (as many as the grid has points per piece), inverted piecewise linearly.
  const double pieces = std::max(std::round((end - begin) / path.step()), 1.0);
  const int fine = static_cast<int>(pieces * std::max(4.0, std::ceil(N / pieces)));
  const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(fine + 1, begin, end);
  Eigen::VectorXd speed(fine + 1), measure(fine + 1);
  {
    Eigen::VectorXd q(path.dof()), dq(path.dof()), ddq(path.dof());
    for (int k = 0; k <= fine; ++k) {
      path.evaluate(u[k], q, dq, ddq);
      speed[k] = dq.cwiseAbs().dot(w);
    }
  }
  const double floor = 0.05 * std::max(speed.mean(), 1e-300);
  measure[0] = 0.0;
  for (int k = 1; k <= fine; ++k)
    measure[k] = measure[k - 1] + 0.5 * (speed[k - 1] + speed[k] + 2.0 * floor) * (u[k] - u[k - 1]);
  g.s.resize(N + 1);
  int k = 0;
  for (int i = 0; i <= N; ++i) {
    const double target = measure[fine] * i / N;
    while (k + 1 < fine && measure[k + 1] < target) ++k;
    const double span = measure[k + 1] - measure[k];
    const double f = span > 0.0 ? std::clamp((target - measure[k]) / span, 0.0, 1.0) : 0.0;
    g.s[i] = u[k] + f * (u[k + 1] - u[k]);
  }
  g.s[0] = begin;
  g.s[N] = end;
  // Where the motion leaves and comes back to rest are grid points (add_rest_constraint).
  for (const double knot : {path.motion_begin(), path.motion_end()}) {
    if (knot <= begin || knot >= end) continue;
    Eigen::Index nearest = 0;
    (g.s.array() - knot).abs().minCoeff(&nearest);
    if (nearest > 0 && nearest < N) g.s[nearest] = knot;
  }
  if (!knots.empty()) {
    std::vector<double> s(g.s.data(), g.s.data() + N + 1);
    s.insert(s.end(), knots.begin(), knots.end());
    std::sort(s.begin(), s.end());
    // A metric point on a knot (a motion end snapped there) once.
    s.erase(std::unique(s.begin(), s.end(), [&](double a, double b) { return b - a <= 1e-9 * h; }),
            s.end());
    g.s = Eigen::Map<const Eigen::VectorXd>(s.data(), static_cast<Eigen::Index>(s.size()));
    N = static_cast<int>(s.size()) - 1;
  }
  return grid_at(path, std::move(g.s));
}

PathGrid grid_at(const JointPathSpline& path, Eigen::VectorXd s) {
  PathGrid g;
  g.s = std::move(s);
  const Eigen::Index N = g.s.size() - 1;
  g.q.resize(N + 1, path.dof());
  g.dq.resize(N + 1, path.dof());
  g.ddq.resize(N + 1, path.dof());
  g.dddq.resize(N + 1, path.dof());
  Eigen::VectorXd q(path.dof()), dq(path.dof()), ddq(path.dof()), dddq(path.dof());
  for (Eigen::Index i = 0; i <= N; ++i) {
    path.evaluate(g.s[i], q, dq, ddq);
    path.third_derivative(g.s[i], dddq);
    g.q.row(i) = q.transpose();
    g.dq.row(i) = dq.transpose();
    g.ddq.row(i) = ddq.transpose();
    g.dddq.row(i) = dddq.transpose();
  }
  return g;
}

PathConstraints::PathConstraints(int points)
    : x_max(Eigen::VectorXd::Constant(points, kInf)),
      x_bounds(points, 0),
      a(points, 0),
      b(points, 0),
      lo(points, 0),
      hi(points, 0) {}

void add_velocity_constraint(const PathGrid& grid, const Eigen::VectorXd& velocity,
                             PathConstraints& c) {
  add_joint_x_bounds(
      grid.dq, velocity, LimitKind::kVelocity,
      [](double limit, double d) { return (limit / d) * (limit / d); }, c);
}

void add_acceleration_constraint(const PathGrid& grid, const Eigen::VectorXd& acceleration,
                                 PathConstraints& c, const Eigen::MatrixXd& share) {
  const int count = static_cast<int>(acceleration.array().isFinite().count());
  Eigen::Index r = add_rows(c, count);
  for (Eigen::Index j = 0; j < acceleration.size(); ++j) {
    if (!std::isfinite(acceleration[j])) continue;
    c.a.col(r) = grid.dq.col(j);
    c.b.col(r) = grid.ddq.col(j);
    c.hi.col(r).setConstant(acceleration[j]);
    if (share.size()) c.hi.col(r) = c.hi.col(r).cwiseProduct(share.col(j));
    c.lo.col(r) = -c.hi.col(r);
    c.rows.push_back({static_cast<int>(j), LimitKind::kAcceleration, acceleration[j]});
    ++r;
  }
}

void add_torque_constraint(const PathGrid& grid, const InverseDynamics& dynamics,
                           const Eigen::VectorXd& effort, PathConstraints& c) {
  const int n = static_cast<int>(effort.size());
  const Eigen::Index r0 = add_rows(c, n);
  Eigen::VectorXd q(n), dq(n), ddq(n), m(n), cx(n), g(n);
  for (int i = 0; i < c.points(); ++i) {
    q = grid.q.row(i).transpose();
    dq = grid.dq.row(i).transpose();
    ddq = grid.ddq.row(i).transpose();
    dynamics.path_torques(q, dq, ddq, m, cx, g);
    for (int j = 0; j < n; ++j) {
      c.a(i, r0 + j) = m[j];
      c.b(i, r0 + j) = cx[j];
      c.lo(i, r0 + j) = -effort[j] - g[j];
      c.hi(i, r0 + j) = effort[j] - g[j];
    }
  }
  for (int j = 0; j < n; ++j) c.rows.push_back({j, LimitKind::kTorque, effort[j]});
}

void add_rest_constraint(const PathGrid& grid, const JointPathSpline& path, PathConstraints& c) {
  Eigen::VectorXd bound = Eigen::VectorXd::Constant(c.points(), kInf);
  for (int i = 0; i < c.points(); ++i) {
    if (grid.s[i] == path.motion_begin() && path.begin_slope().cwiseAbs().maxCoeff() > 0.0)
      bound[i] = 0.0;
    if (grid.s[i] == path.motion_end() && path.end_slope().cwiseAbs().maxCoeff() > 0.0)
      bound[i] = 0.0;
  }
  add_x_bound(bound, {-1, LimitKind::kRest, 0.0}, c);
}

void add_jerk_pace_constraint(const PathGrid& grid, const Eigen::VectorXd& jerk, double share,
                              PathConstraints& c) {
  add_joint_x_bounds(
      grid.dddq, jerk, LimitKind::kJerk,
      [share](double limit, double d) { return std::pow(share * limit / d, 2.0 / 3.0); }, c);
}

void add_pace_constraint(const Eigen::VectorXd& pace, PathConstraints& c) {
  add_x_bound(pace.cwiseProduct(pace), {-1, LimitKind::kPace, 0.0}, c);
}

}  // namespace isoemp
