#pragma once

#include <string>

#include <Eigen/Geometry>

namespace isoemp {

// A solid the robot must keep clear of, in frame W.
struct Obstacle {
  enum class Type { kSphere, kBox, kCapsule, kMesh, kPlane };
  Type type = Type::kSphere;
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre and orientation
  double radius = 0.0;                                     // sphere, capsule
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          // box: full edge lengths
  double length = 0.0;  // capsule: distance between the two sphere centres, along local z
  std::string mesh;     // mesh: a file path (STL, OBJ, DAE); collides as its convex hull
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  // mesh
  // plane: the half-space normal . x <= offset is solid (a table top: normal +z, offset = height)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
};

}  // namespace isoemp
