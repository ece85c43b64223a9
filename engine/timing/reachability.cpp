#include "timing/reachability.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isoemp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Bounds on u linear in x: u <= p + q x (upper) or u >= p + q x (lower).
struct UBounds {
  double up_p[512], up_q[512], lo_p[512], lo_q[512];  // two per row and point, 255 rows
  int ups = 0, los = 0;
  double x_lo = 0.0, x_hi = kInf;  // bounds on x alone
  void upper(double p, double q) { up_p[ups] = p, up_q[ups++] = q; }
  void lower(double p, double q) { lo_p[los] = p, lo_q[los++] = q; }
};

// Row a u + b x in [lo, hi] as bounds on u (or on x where a is negligible).
void add_row(double a, double b, double lo, double hi, UBounds& u) {
  const double scale = std::abs(b) + 1e-300;
  if (std::abs(a) <= 1e-12 * scale || a == 0.0) {
    // b x in [lo, hi] with x >= 0.
    if (b > 0.0) {
      if (std::isfinite(hi)) u.x_hi = std::min(u.x_hi, hi / b);
      if (std::isfinite(lo)) u.x_lo = std::max(u.x_lo, lo / b);
    } else if (b < 0.0) {
      if (std::isfinite(lo)) u.x_hi = std::min(u.x_hi, lo / b);
      if (std::isfinite(hi)) u.x_lo = std::max(u.x_lo, hi / b);
    } else if (lo > 0.0 || hi < 0.0) {
      u.x_hi = -1.0;  // 0 outside [lo, hi]: nothing is feasible
    }
    return;
  }
  const double q = -b / a;
  if (a > 0.0) {
    if (std::isfinite(hi)) u.upper(hi / a, q);
    if (std::isfinite(lo)) u.lower(lo / a, q);
  } else {
    if (std::isfinite(lo)) u.upper(lo / a, q);
    if (std::isfinite(hi)) u.lower(hi / a, q);
  }
}

// The stage's bounds on u: point i's rows at (u, x) and, as TOPP-RA's interpolation scheme
// does, point i+1's rows at (u, x + 2 ds u), so that a limit holds at both ends of the step
// (collocation alone lets u run free where q' = 0, at a rest or a turn).
void collect(const PathConstraints& c, int i, double ds, double next_lo, double next_hi,
             UBounds& u) {
  u.x_hi = c.x_max[i];
  for (Eigen::Index r = 0; r < c.a.cols(); ++r)
    add_row(c.a(i, r), c.b(i, r), c.lo(i, r), c.hi(i, r), u);
  if (i + 1 < c.points()) {
    for (Eigen::Index r = 0; r < c.a.cols(); ++r) {
      add_row(c.a(i + 1, r) + 2.0 * ds * c.b(i + 1, r), c.b(i + 1, r), c.lo(i + 1, r),
              c.hi(i + 1, r), u);
    }
  }
  // next_lo <= x + 2 ds u <= next_hi.
  if (std::isfinite(next_hi)) u.upper(next_hi / (2.0 * ds), -1.0 / (2.0 * ds));
  if (std::isfinite(next_lo)) u.lower(next_lo / (2.0 * ds), -1.0 / (2.0 * ds));
}

// Fourier-Motzkin: a u exists iff every lower bound is below every upper bound. Exact, and
// quadratic in the bounds: the fallback where the supporting-pair search below cannot run.
void eliminated_x_range(const UBounds& u, double& lo, double& hi) {
  lo = u.x_lo;
  hi = u.x_hi;
  for (int l = 0; l < u.los; ++l) {
    for (int k = 0; k < u.ups; ++k) {
      const double dq = u.lo_q[l] - u.up_q[k], dp = u.up_p[k] - u.lo_p[l];
      // dq x <= dp
      if (dq > 0.0) {
        hi = std::min(hi, dp / dq);
      } else if (dq < 0.0) {
        lo = std::max(lo, dp / dq);
      } else if (dp < 0.0) {
        hi = -kInf;
      }
    }
  }
}

// The gap at x between the highest lower bound on u and the lowest upper one, and that pair's
// slope in x. The gap is convex in x (a maximum minus a minimum of lines), so the pair's line
// is a minorant of it that touches at x.
struct Gap {
  double value, slope, scale;
};
Gap gap_at(const UBounds& u, double x) {
  double L = -kInf, Lq = 0.0, U = kInf, Uq = 0.0;
  for (int l = 0; l < u.los; ++l) {
    const double v = u.lo_p[l] + u.lo_q[l] * x;
    if (v > L) L = v, Lq = u.lo_q[l];
  }
  for (int k = 0; k < u.ups; ++k) {
    const double v = u.up_p[k] + u.up_q[k] * x;
    if (v < U) U = v, Uq = u.up_q[k];
  }
  return {L - U, Lq - Uq, std::max(std::abs(L), std::abs(U))};
}

// The end of {x : gap(x) <= 0} nearest `from` (inside [x_lo, x_hi]), walking towards the
// other end `to`: each step goes to the root of the active pair's line, which the convexity
// keeps on the near side of the set's end (Newton's method on a convex piecewise-linear
// function: monotone, and exact after as many steps as pairs it meets, one to three on a
// path). Returns false where it cannot tell (a stall in rounding); `x` is NaN if the set is
// empty.
bool nearest_feasible(const UBounds& u, double from, double to, double& x) {
  const double direction = to >= from ? 1.0 : -1.0;
  x = from;
  for (int step = 0; step < 32; ++step) {
    const Gap g = gap_at(u, x);
    if (g.value <= 1e-12 * g.scale) return true;
    // Moving towards `to` must close the gap.
    if (!(direction * g.slope < 0.0)) {
      x = std::numeric_limits<double>::quiet_NaN();
      return true;
    }
    const double next = x - g.value / g.slope;
    if (!(direction * (next - x) > 0.0)) return false;
    if (direction * (next - to) > 0.0) {
      x = std::numeric_limits<double>::quiet_NaN();
      return true;
    }
    x = next;
  }
  return false;
}

}  // namespace

void stage_x_range(const PathConstraints& c, int i, double ds, double next_lo, double next_hi,
                   double& lo, double& hi) {
  UBounds u;
  collect(c, i, ds, next_lo, next_hi, u);
  if (u.los == 0 || u.ups == 0 || u.x_lo > u.x_hi) {
    lo = u.x_lo;
    hi = u.x_hi;
    return;
  }
  if (std::isfinite(u.x_hi) && std::isfinite(u.x_lo) && nearest_feasible(u, u.x_hi, u.x_lo, hi)) {
    if (std::isnan(hi)) {
      lo = 0.0, hi = -kInf;  // empty
      return;
    }
    if (nearest_feasible(u, u.x_lo, hi, lo)) {
      if (std::isnan(lo)) lo = hi;  // rounding: the set is the single point hi
      return;
    }
  }
  eliminated_x_range(u, lo, hi);
}

void stage_u_range(const PathConstraints& c, int i, double x, double ds, double next_lo,
                   double next_hi, double& lo, double& hi) {
  UBounds u;
  collect(c, i, ds, next_lo, next_hi, u);
  lo = -kInf;
  hi = kInf;
  for (int k = 0; k < u.ups; ++k) hi = std::min(hi, u.up_p[k] + u.up_q[k] * x);
  for (int l = 0; l < u.los; ++l) lo = std::max(lo, u.lo_p[l] + u.lo_q[l] * x);
}

PathProfile reachability_profile(const PathConstraints& c, const Eigen::VectorXd& ds,
                                 double x_start) {
  const int N = c.points() - 1;
  PathProfile p;
  p.x = Eigen::VectorXd::Zero(N + 1);
  p.u = Eigen::VectorXd::Zero(N);
  p.controllable_lo.resize(N + 1);
  p.controllable_hi.resize(N + 1);
  double lo = 0.0, hi = 0.0;
  stage_x_range(c, N, 1.0, -kInf, kInf, lo, hi);
  for (int i = N;; --i) {
    // A set that rounding leaves a hair inverted is the single point it closed onto.
    if (lo > hi && lo - hi <= 1e-9 * std::max(1.0, std::abs(hi))) lo = hi;
    if (!(lo <= hi) || hi < 0.0) {
      p.failed_at = i;
      return p;
    }
    p.controllable_lo[i] = std::max(lo, 0.0);
    p.controllable_hi[i] = hi;
    if (i == 0) break;
    stage_x_range(c, i - 1, ds[i - 1], p.controllable_lo[i], p.controllable_hi[i], lo, hi);
  }
  if (p.controllable_lo[0] > x_start) {
    p.failed_at = 0;
    return p;
  }
  p.x[0] = std::min(x_start, p.controllable_hi[0]);
  for (int i = 0; i < N; ++i) {
    double u_lo = 0.0, u_hi = 0.0;
    stage_u_range(c, i, p.x[i], ds[i], p.controllable_lo[i + 1], p.controllable_hi[i + 1], u_lo,
                  u_hi);
    // The greedy choice; where rounding left the interval a hair empty, its upper end.
    const double u = u_hi;
    const double next =
        std::clamp(p.x[i] + 2.0 * ds[i] * u, p.controllable_lo[i + 1], p.controllable_hi[i + 1]);
    p.u[i] = (next - p.x[i]) / (2.0 * ds[i]);
    p.x[i + 1] = next;
  }
  p.feasible = true;
  return p;
}

}  // namespace isoemp
