#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace isoemp {

// One visual or collision element of a URDF link, in the link's frame.
struct LinkShape {
  enum class Type { kBox, kCylinder, kSphere, kMesh };
  Type type = Type::kBox;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();   // box: full edge lengths
  double radius = 0.0;                              // cylinder, sphere
  double length = 0.0;                              // cylinder, along local z
  std::string mesh;                                 // mesh: a resolved file path
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  // mesh
  // Visuals: the URDF material's colour (inline, or named at robot level) when has_material;
  // otherwise a mesh draws its own material colours, anything else this neutral light grey.
  Eigen::Vector4d rgba = Eigen::Vector4d(0.7, 0.7, 0.7, 1.0);
  bool has_material = false;
};

}  // namespace isoemp
