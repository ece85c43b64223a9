#include "resize_handles.h"

#include <algorithm>

namespace isoemp::editor {

std::vector<ResizeHandle> resize_handles(const Obstacle& o, const Eigen::Vector3d& side) {
  using K = ResizeHandle::Kind;
  const Eigen::Vector3d c = o.pose.translation();
  const Eigen::Matrix3d R = o.pose.linear();
  std::vector<ResizeHandle> out;
  switch (o.type) {
    case Obstacle::Type::kSphere:
      out.push_back({K::kRadius, c + o.radius * side, side});
      break;
    case Obstacle::Type::kBox:
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d axis = R.col(i);
        out.push_back(
            {static_cast<K>(static_cast<int>(K::kBoxX) + i), c + 0.5 * o.size[i] * axis, axis});
      }
      break;
    case Obstacle::Type::kCapsule: {
      const Eigen::Vector3d z = R.col(2);
      // The ends' grips sit on the caps' tips, where the user sees the capsule end.
      out.push_back({K::kCapsuleTop, c + (0.5 * o.length + o.radius) * z, z});
      out.push_back({K::kCapsuleBottom, c - (0.5 * o.length + o.radius) * z, -z});
      // The radius grip faces the user, across the axis.
      Eigen::Vector3d across = side - side.dot(z) * z;
      across = across.norm() > 1e-6 ? across.normalized() : R.col(0);
      out.push_back({K::kRadius, c + o.radius * across, across});
      break;
    }
    default:
      break;
  }
  return out;
}

void resize_obstacle(Obstacle& o, ResizeHandle::Kind kind, double s) {
  using K = ResizeHandle::Kind;
  constexpr double kMin = 0.005;
  switch (kind) {
    case K::kRadius:
      o.radius = std::max(s, kMin);
      break;
    case K::kBoxX:
    case K::kBoxY:
    case K::kBoxZ:
      o.size[static_cast<int>(kind) - static_cast<int>(K::kBoxX)] = 2.0 * std::max(s, kMin);
      break;
    case K::kCapsuleTop:
    case K::kCapsuleBottom:
      // The grip is on the cap's tip: the axis' half length is what lies inside it.
      o.length = 2.0 * std::max(s - o.radius, 0.0);
      break;
  }
}

std::string resize_label(ResizeHandle::Kind kind) {
  switch (kind) {
    case ResizeHandle::Kind::kRadius:
      return "radius";
    case ResizeHandle::Kind::kBoxX:
      return "size x";
    case ResizeHandle::Kind::kBoxY:
      return "size y";
    case ResizeHandle::Kind::kBoxZ:
      return "size z";
    default:
      return "length";
  }
}

}  // namespace isoemp::editor
