#include "collision/closed_form_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace isoemp {

double point_segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double dd = d.squaredNorm();
  const double s = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + s * d - p).norm();
}

double segment_segment_distance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                const Eigen::Vector3d& b0, const Eigen::Vector3d& b1) {
  // Ericson, Real-Time Collision Detection, 5.1.9: the closest parameters s on a, t on b.
  const Eigen::Vector3d da = a1 - a0, db = b1 - b0, r = a0 - b0;
  const double a = da.squaredNorm(), e = db.squaredNorm(), f = db.dot(r);
  if (a <= 0.0) return point_segment_distance(a0, b0, b1);
  if (e <= 0.0) return point_segment_distance(b0, a0, a1);
  const double b = da.dot(db), c = da.dot(r);
  const double denom = a * e - b * b;
  // Parallel (or nearly): any s gives the distance once t is clamped and s re-solved.
  double s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  return (a0 + s * da - (b0 + t * db)).norm();
}

double point_box_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
  const Eigen::Vector3d q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

double segment_box_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& half) {
  // The squared distance f(t) of a + t (b - a) to the box is convex and piecewise quadratic,
  // its pieces split where a coordinate crosses a face plane: minimize each piece exactly.
  // An end inside (or on) the box: the distance is 0, which the pieces below find too (but
  // for rounding), after six divisions. Most of golf_lwr4_arm's penetrations are so.
  if ((a.cwiseAbs() - half).maxCoeff() <= 0.0 || (b.cwiseAbs() - half).maxCoeff() <= 0.0)
    return 0.0;
  const Eigen::Vector3d d = b - a;
  auto squared = [&](double t) {
    const Eigen::Vector3d x = a + t * d;
    return (x.cwiseAbs() - half).cwiseMax(0.0).squaredNorm();
  };
  double breaks[8];
  int n = 0;
  breaks[n++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (double side : {-half[i], half[i]}) {
      const double t = (side - a[i]) / d[i];
      if (!(t > 0.0 && t < 1.0)) continue;
      int k = n++;  // insertion sort: at most six breaks
      for (; breaks[k - 1] > t; --k) breaks[k] = breaks[k - 1];
      breaks[k] = t;
    }
  }
  breaks[n++] = 1.0;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k + 1 < n; ++k) {
    const double t0 = breaks[k], t1 = breaks[k + 1];
    const double mid = 0.5 * (t0 + t1);
    // On this piece each coordinate is below, inside or above its slab throughout.
    double num = 0.0, den = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double x = a[i] + mid * d[i];
      if (x > half[i]) {
        num += d[i] * (a[i] - half[i]);
      } else if (x < -half[i]) {
        num += d[i] * (a[i] + half[i]);
      } else {
        continue;
      }
      den += d[i] * d[i];
    }
    const double t = den > 0.0 ? std::clamp(-num / den, t0, t1) : mid;  // mid: inside
    best = std::min(best, squared(t));
    if (best == 0.0) break;
  }
  return std::sqrt(best);
}

double segment_box_depth(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& half) {
  // The segment minus the box is a zonotope whose facet normals are the box's face normals
  // and d x (each box edge); the depth is the smallest overlap along one of them.
  const Eigen::Vector3d c = 0.5 * (a + b), d = b - a;
  double depth = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i)
    depth = std::min(depth, half[i] + 0.5 * std::abs(d[i]) - std::abs(c[i]));
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d n = d.cross(Eigen::Vector3d::Unit(i));
    const double length = n.norm();
    if (!(length > 1e-12 * d.norm())) continue;  // d along this edge: a face normal already
    n /= length;
    depth = std::min(depth, half.dot(n.cwiseAbs()) - std::abs(c.dot(n)));  // n . d = 0
  }
  return depth;
}

}  // namespace isoemp
