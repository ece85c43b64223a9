#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "dynamics/inverse_dynamics.h"
#include "timing/joint_path_spline.h"

namespace isoemp {

// The path at the grid points s_0 < ... < s_N [s]: q(s_i), q'(s_i), q''(s_i), q'''(s_i), each
// (N+1) x dof.
struct PathGrid {
  Eigen::VectorXd s;
  Eigen::MatrixXd q, dq, ddq, dddq;
};

// About N intervals over [begin, end] of the spline: its knots inside the motion (where q'',
// linear between them, peaks; when N is at least twice their count), and the rest of equal
// length in the joint-space metric sum_j w_j |q'_j| ds (w: 1 / the velocity limits, so that
// each interval takes about the same time at full speed) blended with 5 % of equal steps in
// s (rests keep a few points). In that metric the path has no hooks: a spline that turns
// sharply within a sample gets no more points there than its joint motion needs.
PathGrid path_grid(const JointPathSpline& path, double begin, double end, int N,
                   const Eigen::VectorXd& w);
// The path at the grid points s (increasing).
PathGrid grid_at(const JointPathSpline& path, Eigen::VectorXd s);

// What a bound limits, for the report of what binds and what cannot be met.
enum class LimitKind { kVelocity, kAcceleration, kTorque, kPace, kRest, kJerk };
const char* limit_kind_name(LimitKind kind);  // "velocity", ...

// The limits at the grid points as linear bounds on (u, x) = (s'', s'^2) (Pham & Pham,
// "A new approach to time-optimal path parameterization based on reachability analysis",
// IEEE T-RO 2018, eq. 3): per point i, 0 <= x <= x_max_i, and per row r,
// lo_ir <= a_ir u + b_ir x <= hi_ir. Each add_* turns one kind of limit into such bounds.
struct PathConstraints {
  // What one bound keeps: the joint, the kind of limit and its value.
  struct Row {
    int joint = -1;  // -1: not a joint's (pace)
    LimitKind kind = LimitKind::kAcceleration;
    double limit = 0.0;  // the limit it keeps [rad/s^2, N m, ...]
  };
  Eigen::VectorXd x_max;  // N+1, the tightest of the bounds on x alone
  // The bounds on x alone by what sets them (N+1 x their count) and what each is.
  Eigen::MatrixXd x_bounds;
  std::vector<Row> x_bound_info;
  Eigen::MatrixXd a, b, lo, hi;  // (N+1) x rows
  std::vector<Row> rows;

  explicit PathConstraints(int points);
  int points() const { return static_cast<int>(x_max.size()); }
};

// |q'_j| s' <= v_j: x <= (v_j / q'_j)^2 (no bound where q'_j = 0).
void add_velocity_constraint(const PathGrid& grid, const Eigen::VectorXd& velocity,
                             PathConstraints& c);
// |q'_j u + q''_j x| <= a_j; infinite limits add no row.
// `share` ((N+1) x dof, or empty for all ones) scales each point's limit.
void add_acceleration_constraint(const PathGrid& grid, const Eigen::VectorXd& acceleration,
                                 PathConstraints& c,
                                 const Eigen::MatrixXd& share = Eigen::MatrixXd());
// |tau_j| <= effort_j with tau = m(s) u + c(s) x + g(s), m = M q', c = M q'' + C(q, q') q'
// and g the gravity torques, each from a recursive Newton-Euler call at every point.
void add_torque_constraint(const PathGrid& grid, const InverseDynamics& dynamics,
                           const Eigen::VectorXd& effort, PathConstraints& c);
// s' = 0 where the motion leaves or comes back to rest (the spline's ends, grid points of
// path_grid) with a slope: the robot starts and stops at rest (TOPP-RA's s'_0 = s'_N = 0).
void add_rest_constraint(const PathGrid& grid, const JointPathSpline& path, PathConstraints& c);
// The part of a joint's jerk q' s''' + 3 q'' s' s'' + q''' s'^3 that the path's own bends set
// at a pace, |q'''_j| s'^3 <= share * jerk_j: x <= (share jerk_j / |q'''_j|)^(2/3). The
// rest of the jerk is the averaging's (timing/moving_average.h).
void add_jerk_pace_constraint(const PathGrid& grid, const Eigen::VectorXd& jerk, double share,
                              PathConstraints& c);
// s' <= pace_i: x <= pace_i^2 (the demonstrated pace in "follow", a cap in "fastest").
void add_pace_constraint(const Eigen::VectorXd& pace, PathConstraints& c);

}  // namespace isoemp
