#pragma once

#include <Eigen/Core>

namespace isoemp {

// Exact distances between points, segments and boxes: the cores of the spheres, capsules and
// boxes that make up most robots and scenes. CollisionWorld answers these pairs without
// GJK/EPA.

// Distance from p to the segment [a, b] (a == b allowed).
double point_segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b);

// Distance between the segments [a0, a1] and [b0, b1] (either may be a point).
double segment_segment_distance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                const Eigen::Vector3d& b0, const Eigen::Vector3d& b1);

// Signed distance from p, in the box's frame, to the box [-half, half]: negative inside, the
// depth below the nearest face.
double point_box_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& half);

// Distance from the segment [a, b], in the box's frame, to the box [-half, half]; 0 when they
// touch or overlap.
double segment_box_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& half);

// Penetration depth of the segment [a, b] into the box [-half, half] (box frame): the
// shortest translation that separates them. Meaningful when segment_box_distance is 0.
double segment_box_depth(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& half);

}  // namespace isoemp
