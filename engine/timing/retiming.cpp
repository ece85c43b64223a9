#include "timing/retiming.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

#include "common/error.h"
#include "dynamics/inverse_dynamics.h"
#include "dynamics/joint_rates.h"
#include "dynamics/limits_verdict.h"
#include "timing/joint_path_spline.h"
#include "timing/moving_average.h"
#include "timing/path_constraints.h"
#include "timing/reachability.h"

namespace isoemp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A limit binds at a grid point when the profile uses it to within this fraction.
constexpr double kBindingTolerance = 1e-3;
// Under a jerk limit, the share of it the path's own bends may take (q''' s'^3); the
// averaging and the path's curvature take the rest.
constexpr double kJerkPaceShare = 0.5;
// Tries of the limits verdict on the delivered samples before they are handed back.
constexpr int kAttempts = 8;

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

const char* unit(const RobotModel& model, int joint, LimitKind kind) {
  const bool revolute = model.joints()[joint].is_revolute();
  switch (kind) {
    case LimitKind::kVelocity:
      return revolute ? "rad/s" : "m/s";
    case LimitKind::kAcceleration:
      return revolute ? "rad/s^2" : "m/s^2";
    default:
      return revolute ? "N m" : "N";
  }
}

// Why the backward pass found point `failed` without a controllable set: the first point
// along the path where a limit breaks even at rest (a gravity torque above the effort), else
// the failed point itself.
std::string infeasible_text(const RobotModel& model, const PathConstraints& c,
                            const Eigen::VectorXd& grid, int failed) {
  for (int i = 0; i < c.points(); ++i) {
    for (size_t r = 0; r < c.rows.size(); ++r) {
      if (c.lo(i, r) <= 0.0 && 0.0 <= c.hi(i, r)) continue;
      const double s = grid[i];
      const PathConstraints::Row& row = c.rows[r];
      const double at_rest = row.kind == LimitKind::kTorque ? row.limit - c.hi(i, r) : 0.0;
      return "timing: joint '" + model.joints()[row.joint].name + "' " + limit_kind_name(row.kind) +
             ": " + (row.kind == LimitKind::kTorque ? "gravity alone needs " : "at rest needs ") +
             number_text(std::abs(at_rest)) + " " + unit(model, row.joint, row.kind) +
             " at path time " + number_text(s) + " s, over its limit of " + number_text(row.limit) +
             " " + unit(model, row.joint, row.kind);
    }
  }
  return "timing: no timing keeps the limits at path time " + number_text(grid[failed]) +
         " s (the path cannot pass there within them)";
}

Eigen::VectorXd binding_fractions(const PathConstraints& c, const PathProfile& p, int dof,
                                  double& pace_binding) {
  const int points = c.points();
  Eigen::VectorXd count = Eigen::VectorXd::Zero(dof);
  double pace = 0.0;
  std::vector<bool> binds(dof);
  for (int i = 0; i < points; ++i) {
    std::fill(binds.begin(), binds.end(), false);
    const double x = p.x[i];
    const double u = p.u.size() ? p.u[std::min<Eigen::Index>(i, p.u.size() - 1)] : 0.0;
    for (Eigen::Index k = 0; k < c.x_bounds.cols(); ++k) {
      if (!(x >= (1.0 - kBindingTolerance) * c.x_bounds(i, k))) continue;
      const PathConstraints::Row& info = c.x_bound_info[k];
      if (info.kind == LimitKind::kPace) {
        pace += 1.0;
      } else if (info.kind != LimitKind::kRest) {
        binds[info.joint] = true;
      }
    }
    for (size_t r = 0; r < c.rows.size(); ++r) {
      const double value = c.a(i, r) * u + c.b(i, r) * x;
      const double slack = kBindingTolerance * c.rows[r].limit;
      if (value >= c.hi(i, r) - slack || value <= c.lo(i, r) + slack) binds[c.rows[r].joint] = true;
    }
    for (int j = 0; j < dof; ++j) count[j] += binds[j] ? 1.0 : 0.0;
  }
  pace_binding = pace / points;
  return count / points;
}

// What the delivered samples are taken of: the path up to its end, at the rate, at most
// max_samples of them.
struct Delivery {
  const JointPathSpline& path;
  double end, rate, max_samples;
};

// The samples of the path at k / rate along the clock, stretched uniformly (by less than one
// step) so that the last sample falls on the path's end: the motion ends on a tick, not
// between two (which would be a step the robot cannot take at the limits).
void sample(const Delivery& d, const TimeParameterization& clock, Retiming& r) {
  const JointPathSpline& path = d.path;
  const double end = d.end, rate = d.rate;
  const double duration = clock.duration();
  if (!(duration * rate < d.max_samples)) {
    throw Error("timing: the delivered path would take " + number_text(duration) + " s, " +
                number_text(duration * rate) + " samples at " + number_text(rate) +
                " Hz (at most " + number_text(d.max_samples) + ")");
  }
  const int K = static_cast<int>(std::ceil(duration * rate - 1e-9)) + 1;
  r.clock = K > 1 && duration > 0.0 ? clock.slowed((K - 1) / (duration * rate)) : clock;
  r.dt = 1.0 / rate;
  r.s.resize(K);
  r.q.resize(K, path.dof());
  for (int k = 0; k < K; ++k) {
    r.s[k] = k + 1 == K ? end : r.clock.path_time(k / rate);
    r.q.row(k) = path.position(r.s[k]).transpose();
  }
  r.duration = (K - 1) / rate;
}

double jerk_ratio(const Retiming& r, const JointLimits& limits) {
  return (joint_jerks(r.q, r.dt).cwiseAbs().colwise().maxCoeff().transpose().array() /
          limits.jerk.array())
      .maxCoeff();
}

// Under a jerk limit: the time-optimal clock's motion averaged over tau seconds
// (timing/moving_average.h), tau from the accelerations it reaches, widened while that lowers
// the jerk (its s''' term falls as 1 / tau). A jerk the path's own bends set where the
// average runs faster than the optimum did is the guard's (tighten_where_passed); with
// `slow_down`, the last resort, a uniform slow-down (the jerk falls as its cube). Returns tau.
double keep_jerk(const Delivery& d, const TimeParameterization& optimal, const JointLimits& limits,
                 bool slow_down, Retiming& r) {
  const auto averaged = [&](double tau, double slower) {
    TimeParameterization clock =
        moving_average(optimal, d.path.motion_begin(), d.path.motion_end(), tau, 0.25 / d.rate);
    if (slower > 1.0) clock = clock.slowed(slower);
    sample(d, clock, r);
    return jerk_ratio(r, limits);
  };
  const Eigen::MatrixXd qdd = joint_accelerations(r.q, r.dt);
  // No wider than the motion: a window past it only delays the motion.
  double tau = std::clamp(
      (qdd.cwiseAbs().colwise().maxCoeff().transpose().array() / limits.jerk.array()).maxCoeff(),
      r.dt, std::max(optimal.duration(), r.dt));
  double ratio = averaged(tau, 1.0);
  for (int k = 0; k < 20 && ratio > 1.0 && tau < optimal.duration(); ++k) {
    const double wider = tau * std::min(ratio, 4.0) * 1.01;
    const double next = averaged(wider, 1.0);
    if (!(next < 0.9 * ratio)) {
      averaged(tau, 1.0);
      break;
    }
    tau = wider;
    ratio = next;
  }
  for (double slower = 1.0; slow_down && ratio > 1.0 && slower < 1e4;) {
    slower *= std::cbrt(std::min(ratio, 8.0)) * 1.002;
    ratio = averaged(tau, slower);
  }
  return tau;
}

// Where a delivered sample passes a limit between the grid points (finite differences, as the
// verdict): with `refine`, the grid intervals within two samples of it are halved (midpoints);
// otherwise, and for a jerk, the grid points there (within the jerk's averaging window too)
// and the nearest on either side are tightened by the excess, a little more for margin. A
// velocity or jerk lowers the pace below the profile's (s' scales velocity, about s'^3 the
// jerk), an acceleration that joint's share of its limit (the bound on s'' and s'^2 together:
// a pace cap alone cannot lower the s'' a stop there needs).
void tighten_where_passed(const Eigen::VectorXd& grid, const TimeParameterization& profile,
                          const Retiming& r, const JointLimits& limits, double window, bool refine,
                          Eigen::VectorXd& pace, Eigen::MatrixXd& acceleration_share,
                          std::vector<double>& midpoints) {
  const Eigen::MatrixXd qd = joint_velocities(r.q, r.dt), qdd = joint_accelerations(r.q, r.dt);
  const bool jerk = limits.jerk.size() == r.q.cols();
  const Eigen::MatrixXd qddd = jerk ? joint_jerks(r.q, r.dt) : Eigen::MatrixXd();
  const Eigen::Index K = r.q.rows();
  const Eigen::Index reach = 2 + static_cast<Eigen::Index>(std::ceil(window / r.dt));
  // Per grid point and joint, the largest acceleration excess of the samples near it.
  Eigen::MatrixXd worst = Eigen::MatrixXd::Ones(grid.size(), r.q.cols());
  for (Eigen::Index k = 0; k < K; ++k) {
    const double velocity_over =
        (qd.row(k).cwiseAbs().transpose().array() / limits.velocity.array()).maxCoeff();
    double over = velocity_over;  // of the pace
    if (jerk) {
      over = std::max(
          over,
          std::cbrt((qddd.row(k).cwiseAbs().transpose().array() / limits.jerk.array()).maxCoeff()));
    }
    const Eigen::ArrayXd acceleration_over =
        qdd.row(k).cwiseAbs().transpose().array() / limits.acceleration.array();
    if (!(over > 1.0) && !(acceleration_over.maxCoeff() > 1.0)) continue;
    const double s0 = r.s[std::max<Eigen::Index>(k - reach, 0)];
    const double s1 = r.s[std::min<Eigen::Index>(k + reach, K - 1)];
    // The grid points in [s0, s1] and the two around it (a sparse stretch of the grid may
    // have none inside).
    const Eigen::Index first = std::max<Eigen::Index>(
        std::upper_bound(grid.data(), grid.data() + grid.size(), s0) - grid.data() - 1, 0);
    const Eigen::Index last = std::min<Eigen::Index>(
        std::lower_bound(grid.data(), grid.data() + grid.size(), s1) - grid.data(),
        grid.size() - 1);
    // A velocity or an acceleration passed between the grid points: first the grid is made
    // finer there (each of those intervals halved); where that has not helped, the limits.
    // (Not under a jerk limit: there the average, not the grid, runs past them.)
    if (refine && (velocity_over > 1.0 || acceleration_over.maxCoeff() > 1.0)) {
      for (Eigen::Index i = first; i < last; ++i)
        midpoints.push_back(0.5 * (grid[i] + grid[i + 1]));
      if (!(over > velocity_over)) continue;  // a jerk passed too: the pace below
    }
    for (Eigen::Index i = first; i <= last; ++i) {
      if (over > 1.0) {
        pace[i] = std::min(pace[i], std::sqrt(std::max(profile.x()[i], 0.0)) / (over * 1.002));
      }
      worst.row(i) = worst.row(i).cwiseMax(acceleration_over.matrix().transpose());
    }
  }
  std::sort(midpoints.begin(), midpoints.end());
  midpoints.erase(std::unique(midpoints.begin(), midpoints.end()), midpoints.end());
  // Below the share the grid kept (the excess is between its points), once per point.
  for (Eigen::Index i = 0; i < worst.rows(); ++i)
    for (Eigen::Index j = 0; j < worst.cols(); ++j)
      if (worst(i, j) > 1.0) acceleration_share(i, j) /= worst(i, j) * 1.002;
}

// The grid with the midpoints added (path_grid's points stay); a new point's pace is the mean
// of its neighbours' (a rest's 0 beside it would stall the path), its shares the lower.
void refine_grid(const JointPathSpline& path, const std::vector<double>& midpoints, PathGrid& grid,
                 Eigen::VectorXd& pace, Eigen::MatrixXd& acceleration_share) {
  const Eigen::Index old = grid.s.size(), points = old + midpoints.size();
  Eigen::VectorXd s(points), new_pace(points);
  Eigen::MatrixXd new_share(points, acceleration_share.cols());
  Eigen::Index i = 0, m = 0;
  for (Eigen::Index k = 0; k < points; ++k) {
    if (m < static_cast<Eigen::Index>(midpoints.size()) && (i == old || midpoints[m] < grid.s[i])) {
      // Between grid points i - 1 and i.
      s[k] = midpoints[m++];
      new_pace[k] = 0.5 * (pace[i - 1] + pace[i]);
      new_share.row(k) = acceleration_share.row(i - 1).cwiseMin(acceleration_share.row(i));
    } else {
      s[k] = grid.s[i];
      new_pace[k] = pace[i];
      new_share.row(k) = acceleration_share.row(i++);
    }
  }
  grid = grid_at(path, std::move(s));
  pace = std::move(new_pace);
  acceleration_share = std::move(new_share);
}

}  // namespace

const char* timing_mode_name(TimingMode mode) {
  return mode == TimingMode::kFollow    ? "follow"
         : mode == TimingMode::kFastest ? "fastest"
                                        : "fixed";
}

Retiming retime(const Eigen::MatrixXd& q, double dt, const RobotModel& model,
                const JointLimits& limits, const TimingSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  const int T = static_cast<int>(q.rows());
  const int n = static_cast<int>(q.cols());
  Retiming r;
  r.mode = settings.mode;
  r.demonstrated_duration = dt * std::max(T - 1, 0);
  r.binding = Eigen::VectorXd::Zero(n);
  const double rate = settings.rate > 0.0 ? settings.rate : 1.0 / dt;
  const bool own_rate = std::abs(rate * dt - 1.0) <= 1e-12;
  const auto finish = [&] {
    if (r.time_optimal_duration == 0.0) r.time_optimal_duration = r.duration;
    r.solve_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  if (!q.allFinite() || !std::isfinite(dt) || !(dt > 0.0))
    throw Error("timing: expected a path of finite joint values and a step > 0");
  const JointPathSpline path(q, dt);
  // The path's own clock: its samples as they are, or resampled at the rate.
  const auto own_clock = [&] {
    r.clock = TimeParameterization::identity(0.0, r.demonstrated_duration);
    if (own_rate) {
      r.dt = dt;
      r.q = q;
      r.s.resize(T);
      for (int k = 0; k < T; ++k) r.s[k] = k * dt;  // the samples' own path times
      r.duration = r.demonstrated_duration;
      r.unchanged = true;
    } else {
      sample({path, path.length(), rate, settings.max_samples}, r.clock, r);
    }
    return finish();
  };
  if (T < 2 || settings.mode == TimingMode::kFixed || limits.empty() || !path.moves()) {
    return own_clock();
  }
  const bool follow = settings.mode == TimingMode::kFollow;
  // A pace the robot keeps (by the verdict that judges the result) comes back as it is.
  if (follow && limits_verdict(model, limits, q, dt).worst_ratio <= 1.0) {
    own_clock();
    r.pace_binding = 1.0;
    return finish();
  }

  // "fastest" leaves the rests before and after the motion out.
  const double begin = follow ? 0.0 : path.motion_begin();
  const double end = follow ? path.length() : path.motion_end();
  const int N = settings.grid > 0 ? settings.grid : std::max(1000, 2 * (T - 1));
  Eigen::VectorXd metric = limits.velocity.cwiseInverse();
  for (Eigen::Index j = 0; j < metric.size(); ++j)
    if (!std::isfinite(metric[j]) || !(metric[j] > 0.0)) metric[j] = 1.0;
  const bool jerk = limits.jerk.size() == n;
  const Delivery delivery{path, end, rate, settings.max_samples};
  PathGrid grid = path_grid(path, begin, end, N, metric);
  std::optional<InverseDynamics> dynamics;
  if (settings.torque) {
    try {
      dynamics.emplace(model);
    } catch (const Error&) {
      // No inertials: velocity and acceleration only, as the verdict judges it.
    }
  }
  // The pace bound and the acceleration limits' shares, tightened where the delivered
  // samples' verdict finds a limit passed between the grid points (tighten_where_passed); a
  // torque passed lowers that joint's effort for the grid.
  const Eigen::Index points = grid.s.size();  // about N + 1 (path_grid)
  Eigen::VectorXd pace = Eigen::VectorXd::Constant(points, follow ? 1.0 : settings.max_pace);
  JointLimits kept = limits;
  Eigen::MatrixXd acceleration_share = Eigen::MatrixXd::Ones(points, n);
  // Under a jerk limit, what the time-optimal timing without it takes, for the report.
  double jerk_free = 0.0;
  // Under a jerk limit the optimal profile is averaged until the delivered samples keep it.
  for (int attempt = 0;; ++attempt) {
    const int G = static_cast<int>(grid.s.size()) - 1;
    const Eigen::VectorXd ds = grid.s.tail(G) - grid.s.head(G);
    PathConstraints c(G + 1);
    add_velocity_constraint(grid, kept.velocity, c);
    add_acceleration_constraint(grid, kept.acceleration, c, acceleration_share);
    add_rest_constraint(grid, path, c);
    if (dynamics) add_torque_constraint(grid, *dynamics, kept.effort, c);
    add_pace_constraint(pace, c);
    if (jerk) {
      if (attempt == 0) {
        const PathProfile free = reachability_profile(c, ds, kInf);
        if (free.feasible) jerk_free = TimeParameterization(grid.s, free.x).duration();
      }
      add_jerk_pace_constraint(grid, limits.jerk, kJerkPaceShare, c);
    }
    const PathProfile profile = reachability_profile(c, ds, kInf);
    if (!profile.feasible) throw Error(infeasible_text(model, c, grid.s, profile.failed_at));
    r.grid = N;
    r.binding = binding_fractions(c, profile, n, r.pace_binding);
    const TimeParameterization optimal(grid.s, profile.x);
    r.time_optimal_duration = jerk && jerk_free > 0.0 ? jerk_free : optimal.duration();
    sample(delivery, optimal, r);
    r.unchanged = false;
    const bool last = attempt + 1 == kAttempts;
    const double window = jerk ? keep_jerk(delivery, optimal, limits, last, r) : 0.0;
    const LimitsVerdict verdict = limits_verdict(model, limits, r.q, r.dt);
    // Within a thousandth (the verdict allows 1 %); a torque the grid did not constrain
    // cannot be helped by tightening it.
    if (verdict.worst_ratio <= 1.001 || last) break;
    if (verdict.worst_kind == "torque") {
      if (!dynamics) break;
      kept.effort[verdict.worst_joint] /= verdict.worst_ratio * (1.0 + 1e-3);
      continue;
    }
    // The grid is refined in the first half of the tries, to four times its points at most.
    const bool refine = !jerk && attempt < kAttempts / 2 && grid.s.size() < 4 * points;
    std::vector<double> midpoints;
    tighten_where_passed(grid.s, optimal, r, limits, window, refine, pace, acceleration_share,
                         midpoints);
    if (!midpoints.empty()) refine_grid(path, midpoints, grid, pace, acceleration_share);
  }
  return finish();
}

}  // namespace isoemp
