#pragma once

#include <Eigen/Core>

#include "timing/path_constraints.h"

namespace isoemp {

// The time-optimal profile x_i = s'(s_i)^2 along a grid with steps ds_i = s_i+1 - s_i
// (TOPP-RA, Pham & Pham 2018): a backward pass computes the controllable sets K_i = [lo_i, hi_i] of
// x, from which the end can be reached within the constraints (x_N within the last point's bounds);
// a forward pass then takes, from x_0, the largest u_i that keeps x_i+1 = x_i + 2 ds_i u_i in
// K_i+1. Each stage is a two-variable linear program in (u, x) whose ends in x are found in
// closed form: the gap between the highest lower and the lowest upper bound on u is convex in
// x, and Newton steps to the root of the active pair's line reach each end exactly (Fourier-
// Motzkin elimination of every pair where rounding stalls them).
struct PathProfile {
  bool feasible = false;
  int failed_at = -1;  // the first grid point whose controllable set is empty (backward)
  Eigen::VectorXd x;   // N+1
  Eigen::VectorXd u;   // N (u_i on [s_i, s_i+1])
  Eigen::VectorXd controllable_lo, controllable_hi;  // N+1, K_i
};

// x_start: the largest x_0 wanted (+inf: as fast as K_0 allows; 0: from rest).
PathProfile reachability_profile(const PathConstraints& constraints, const Eigen::VectorXd& ds,
                                 double x_start);

// The range [lo, hi] of x over (u, x) with 0 <= x <= x_max, the rows of point i, and
// next_lo <= x + 2 ds u <= next_hi (pass -inf / +inf to leave that out). Empty: lo > hi.
void stage_x_range(const PathConstraints& c, int i, double ds, double next_lo, double next_hi,
                   double& lo, double& hi);
// The range [lo, hi] of u at a given x at point i, with the same bounds.
void stage_u_range(const PathConstraints& c, int i, double x, double ds, double next_lo,
                   double next_hi, double& lo, double& hi);

}  // namespace isoemp
