#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace isoemp {

// An indexed triangle mesh with per-vertex normals, in the frame it was built in.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise outside
  // Per-vertex RGBA from the file's own materials; empty when the file gives none (the
  // drawer then picks the colour). Either empty or as long as positions.
  std::vector<Eigen::Vector4f> colors;
  // The colour of a surface nobody coloured: light enough that the lit shading reads.
  static const Eigen::Vector4f kNeutralGrey;

  void append(const TriangleMesh& other,
              const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
  Eigen::AlignedBox3f bounds() const;
};

// Primitives centred at the origin; cylinders, capsules and cones along z.
TriangleMesh make_box(const Eigen::Vector3d& size);
// A cylinder of `radius` and `length` [m], centred at the origin, along z.
TriangleMesh make_cylinder(double radius, double length, int segments = 32);
// A UV sphere of `radius` [m] at the origin.
TriangleMesh make_sphere(double radius, int segments = 24, int rings = 16);
// A capsule: a cylinder of `length` [m] along z between two hemispheres of `radius` [m].
TriangleMesh make_capsule(double radius, double length, int segments = 24, int rings = 8);
TriangleMesh make_cone(double radius, double height, int segments = 24);  // base at z = 0

}  // namespace isoemp
