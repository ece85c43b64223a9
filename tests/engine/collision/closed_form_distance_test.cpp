#include "collision/closed_form_distance.h"

#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace isoemp {
namespace {

double box_gap(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
  return (p.cwiseAbs() - half).cwiseMax(0.0).norm();
}

// The minimum of a convex function on [0, 1] by golden-section search: the oracle.
template <class F>
double minimum(F f) {
  double lo = 0.0, hi = 1.0;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int k = 0; k < 200; ++k) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    (f(a) < f(b) ? hi : lo) = f(a) < f(b) ? b : a;
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
}

TEST(ClosedFormDistance, PointsAndSegments) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0);
  EXPECT_NEAR(point_segment_distance({0.5, 0.3, 0}, a, b), 0.3, 1e-15);
  EXPECT_NEAR(point_segment_distance({2, 0, 0}, a, b), 1.0, 1e-15);
  EXPECT_NEAR(point_segment_distance({2, 0, 0}, a, a), 2.0, 1e-15);  // a point
  // Crossing, parallel (overlapping and apart) and skew segments.
  EXPECT_NEAR(segment_segment_distance(a, b, {0.5, -1, 0.2}, {0.5, 1, 0.2}), 0.2, 1e-15);
  EXPECT_NEAR(segment_segment_distance(a, b, {0.5, 0.1, 0}, {3, 0.1, 0}), 0.1, 1e-15);
  EXPECT_NEAR(segment_segment_distance(a, b, {2, 0.1, 0}, {3, 0.1, 0}), std::hypot(1.0, 0.1),
              1e-15);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d p0(u(rng), u(rng), u(rng)), p1(u(rng), u(rng), u(rng));
    const Eigen::Vector3d q0(u(rng), u(rng), u(rng)), q1(u(rng), u(rng), u(rng));
    const double oracle =
        minimum([&](double s) { return point_segment_distance(p0 + s * (p1 - p0), q0, q1); });
    EXPECT_NEAR(segment_segment_distance(p0, p1, q0, q1), oracle, 1e-9);
  }
}

TEST(ClosedFormDistance, PointsAndSegmentsAgainstABox) {
  const Eigen::Vector3d half(0.1, 0.2, 0.3);
  EXPECT_NEAR(point_box_distance({0.5, 0, 0}, half), 0.4, 1e-15);
  EXPECT_NEAR(point_box_distance({0.05, 0.1, 0}, half), -0.05, 1e-15);  // inside: face depth
  EXPECT_NEAR(point_box_distance({0.2, 0.3, 0.4}, half), std::sqrt(0.03), 1e-15);  // corner
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const double oracle = minimum([&](double t) { return box_gap(a + t * (b - a), half); });
    EXPECT_NEAR(segment_box_distance(a, b, half), oracle, 1e-9)
        << a.transpose() << " " << b.transpose();
  }
  // Along a principal axis (a degenerate direction) and a point.
  EXPECT_NEAR(segment_box_distance({0.3, 0, -1}, {0.3, 0, 1}, half), 0.2, 1e-15);
  EXPECT_NEAR(segment_box_distance({0.3, 0.5, 0}, {0.3, 0.5, 0}, half), std::sqrt(0.13), 1e-15);
  // An end inside or on the box: exactly 0, wherever the other end is.
  EXPECT_EQ(segment_box_distance({0.05, -0.1, 0.2}, {2, 3, -4}, half), 0.0);
  EXPECT_EQ(segment_box_distance({5, 5, 5}, {0.1, 0.2, 0.3}, half), 0.0);  // a corner
  EXPECT_EQ(segment_box_distance({0.1, 0, 0}, {0.1, 0, 0}, half), 0.0);    // a point on a face
  EXPECT_GT(segment_box_distance({0.1 + 1e-12, 0, 0}, {0.1 + 1e-12, 0, 0}, half), 0.0);
}

TEST(ClosedFormDistance, SegmentPenetrationDepthIntoABox) {
  // Through the centre along z: out through the nearer x faces.
  EXPECT_NEAR(segment_box_depth({0, 0, -1}, {0, 0, 1}, {0.1, 0.2, 0.3}), 0.1, 1e-15);
  // Diagonally in the xy-plane: sideways, across the segment (the d x z axis), not a face.
  EXPECT_NEAR(segment_box_depth({-1, -1, 0}, {1, 1, 0}, {0.1, 0.1, 0.3}), 0.1 * std::sqrt(2.0),
              1e-15);
  // Poking in through a face: back out along it.
  EXPECT_NEAR(segment_box_depth({0.5, 0, 0}, {0.05, 0, 0}, {0.1, 0.2, 0.3}), 0.05, 1e-15);
  // Shifting by the depth along the best axis separates; any smaller shift does not.
  const Eigen::Vector3d half(0.1, 0.1, 0.3), a(-1, -1, 0), b(1, 1, 0);
  const Eigen::Vector3d n = Eigen::Vector3d(1, -1, 0).normalized();
  const double depth = segment_box_depth(a, b, half);
  EXPECT_GT(segment_box_distance(a + 1.001 * depth * n, b + 1.001 * depth * n, half), 0.0);
  EXPECT_EQ(segment_box_distance(a + 0.999 * depth * n, b + 0.999 * depth * n, half), 0.0);
}

}  // namespace
}  // namespace isoemp
