#include "timing/retiming.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "common/error.h"
#include "dynamics/inverse_dynamics.h"
#include "dynamics/joint_rates.h"
#include "dynamics/limits_verdict.h"
#include "timing/joint_path_spline.h"
#include "timing/path_constraints.h"
#include "timing/reachability.h"

namespace isoemp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A limit binds at a grid point when the profile uses it to within this fraction.
constexpr double kBindingTolerance = 1e-3;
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

// The samples of the path at k / rate along the clock, stretched uniformly (by less than one
// step) so that the last sample falls on the path's end: the motion ends on a tick, not
// between two (which would be a step the robot cannot take at the limits).
void sample(const JointPathSpline& path, const TimeParameterization& clock, double end, double rate,
            Retiming& r) {
  const double duration = clock.duration();
  if (!(duration * rate < 1e8)) {
    throw Error("timing: the delivered path would take " + number_text(duration) + " s, " +
                number_text(duration * rate) + " samples at " + number_text(rate) +
                " Hz (at most 1e8)");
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

// s' smoothed over 2 w + 1 grid points: a running minimum, then a running mean. Each mean
// is over minima of windows that all hold its own point, so the result never exceeds s'
// there (no velocity or pace bound is broken), while s'' becomes continuous and s''' bounded.
// The ends stay at rest; the minimum is over the inner points, so that no two points in a
// row are at rest.
Eigen::VectorXd smoothed_profile(const Eigen::VectorXd& x, int w) {
  const Eigen::Index N = x.size() - 1;
  if (N < 3 || w <= 0) return x;
  const Eigen::VectorXd v = x.cwiseMax(0.0).cwiseSqrt();
  Eigen::VectorXd m = v, out = v;
  for (Eigen::Index i = 1; i < N; ++i) {
    const Eigen::Index a = std::max<Eigen::Index>(1, i - w);
    const Eigen::Index b = std::min<Eigen::Index>(N - 1, i + w);
    m[i] = v.segment(a, b - a + 1).minCoeff();
  }
  for (Eigen::Index i = 1; i < N; ++i) {
    const Eigen::Index a = std::max<Eigen::Index>(1, i - w);
    const Eigen::Index b = std::min<Eigen::Index>(N - 1, i + w);
    out[i] = m.segment(a, b - a + 1).mean();
  }
  return out.cwiseProduct(out);
}

double jerk_ratio(const Retiming& r, const JointLimits& limits) {
  return (joint_jerks(r.q, r.dt).cwiseAbs().colwise().maxCoeff().transpose().array() /
          limits.jerk.array())
      .maxCoeff();
}

// Where a delivered sample passes a velocity or acceleration limit (finite differences, as
// the verdict), the pace over the grid points within two samples of it is capped below the
// profile's by the excess (s' scales velocity, s'^2 acceleration), a little more for margin.
void lower_pace_where_passed(const Eigen::VectorXd& grid, const TimeParameterization& profile,
                             const Retiming& r, const JointLimits& limits, Eigen::VectorXd& pace) {
  const Eigen::MatrixXd qd = joint_velocities(r.q, r.dt), qdd = joint_accelerations(r.q, r.dt);
  const Eigen::Index K = r.q.rows();
  for (Eigen::Index k = 0; k < K; ++k) {
    const double over = std::max(
        (qd.row(k).cwiseAbs().transpose().array() / limits.velocity.array()).maxCoeff(),
        std::sqrt(
            (qdd.row(k).cwiseAbs().transpose().array() / limits.acceleration.array()).maxCoeff()));
    if (!(over > 1.0)) continue;
    const double s0 = r.s[std::max<Eigen::Index>(k - 2, 0)];
    const double s1 = r.s[std::min<Eigen::Index>(k + 2, K - 1)];
    for (Eigen::Index i = 0; i < grid.size(); ++i) {
      if (grid[i] < s0 || grid[i] > s1) continue;
      const double at = std::sqrt(std::max(profile.x()[i], 0.0));
      pace[i] = std::min(pace[i], at / (over * 1.002));
    }
  }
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
      sample(path, r.clock, path.length(), rate, r);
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
  // A jerk limit: the motion starts and ends with zero acceleration too, as s = J t^3 / 6,
  // which the first and last steps resolve only when halved a dozen times.
  const bool jerk = limits.jerk.size() == n;
  const PathGrid grid = path_grid(path, begin, end, N, metric, jerk ? 12 : 0);
  const int G = static_cast<int>(grid.s.size()) - 1;  // N, or more with the refinement
  const Eigen::VectorXd ds = grid.s.tail(G) - grid.s.head(G);
  std::optional<InverseDynamics> dynamics;
  if (settings.torque) {
    try {
      dynamics.emplace(model);
    } catch (const Error&) {
      // No inertials: velocity and acceleration only, as the verdict judges it.
    }
  }
  // The pace bound, lowered where the delivered samples' verdict finds a velocity or an
  // acceleration passed between the grid points (by the excess: s' scales velocity, s'^2
  // acceleration); a torque passed lowers that joint's effort for the grid.
  Eigen::VectorXd pace = Eigen::VectorXd::Constant(G + 1, follow ? 1.0 : settings.max_pace);
  JointLimits kept = limits;
  // Under a jerk limit the profile is smoothed until the delivered samples keep it.
  for (int attempt = 0;; ++attempt) {
    PathConstraints c(G + 1);
    add_velocity_constraint(grid, kept.velocity, c);
    add_acceleration_constraint(grid, kept.acceleration, c);
    add_rest_constraint(grid, path, c);
    if (dynamics) add_torque_constraint(grid, *dynamics, kept.effort, c);
    add_pace_constraint(pace, c);
    const PathProfile profile = reachability_profile(c, ds, kInf);
    if (!profile.feasible) throw Error(infeasible_text(model, c, grid.s, profile.failed_at));
    r.grid = N;
    r.binding = binding_fractions(c, profile, n, r.pace_binding);
    const TimeParameterization optimal(grid.s, profile.x);
    r.time_optimal_duration = optimal.duration();
    sample(path, optimal, end, rate, r);
    r.unchanged = false;
    // Wider smoothing until the jerk is kept; past the whole grid, a uniform slow-down
    // (the jerk falls as its cube).
    for (int w = 1; jerk && jerk_ratio(r, limits) > 1.0; w *= 2) {
      Eigen::VectorXd x = smoothed_profile(profile.x, std::min(w, G));
      // Leaving and coming back to rest as s = J t^3 / 6 (zero acceleration at the ends):
      // s' <= (J / 2) (6 d / J)^(2/3) at a distance d from the end, J the jerk of s there.
      const double J =
          (limits.jerk.array() /
           path.begin_slope().cwiseAbs().cwiseMax(path.end_slope().cwiseAbs()).array().max(1e-12))
              .minCoeff();
      for (int i = 0; i <= G; ++i) {
        const double d = std::min(grid.s[i] - begin, end - grid.s[i]);
        const double v = 0.5 * J * std::pow(6.0 * std::max(d, 0.0) / J, 2.0 / 3.0);
        x[i] = std::min(x[i], v * v);
      }
      sample(path, TimeParameterization(grid.s, x), end, rate, r);
      for (int k = 0; w > G && k < 60 && jerk_ratio(r, limits) > 1.0; ++k) {
        x *= std::pow(std::min(jerk_ratio(r, limits), 8.0), -2.0 / 3.0);
        sample(path, TimeParameterization(grid.s, x), end, rate, r);
      }
      if (w > G) break;
    }
    const LimitsVerdict verdict = limits_verdict(model, limits, r.q, r.dt);
    // Within a thousandth (the verdict allows 1 %); a torque the grid did not constrain
    // cannot be helped by tightening it.
    if (verdict.worst_ratio <= 1.001 || attempt + 1 == kAttempts) break;
    if (verdict.worst_kind == "torque") {
      if (!dynamics) break;
      kept.effort[verdict.worst_joint] /= verdict.worst_ratio * (1.0 + 1e-3);
      continue;
    }
    lower_pace_where_passed(grid.s, optimal, r, limits, pace);
  }
  return finish();
}

}  // namespace isoemp
