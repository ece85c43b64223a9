#pragma once

#include <string>

#include <Eigen/Geometry>

namespace isoemp {

// A solid the robot must keep clear of, in frame W.
struct Obstacle {
  enum class Type { kSphere, kBox, kCapsule };
  Type type = Type::kSphere;
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre and orientation
  double radius = 0.0;                                     // sphere, capsule
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          // box: full edge lengths
  double length = 0.0;  // capsule: distance between the two sphere centres, along local z
};

}  // namespace isoemp
