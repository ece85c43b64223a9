#include "geometry/triangle_mesh.h"

#include <cmath>

namespace isoemp {

const Eigen::Vector4f TriangleMesh::kNeutralGrey(0.7f, 0.7f, 0.7f, 1.0f);

void TriangleMesh::append(const TriangleMesh& other, const Eigen::Isometry3d& pose) {
  const Eigen::Isometry3f T = pose.cast<float>();
  const auto base = static_cast<std::uint32_t>(positions.size());
  if (!other.colors.empty() || !colors.empty()) {
    colors.resize(base, kNeutralGrey);
    if (other.colors.empty()) {
      colors.resize(base + other.positions.size(), kNeutralGrey);
    } else {
      colors.insert(colors.end(), other.colors.begin(), other.colors.end());
    }
  }
  for (size_t i = 0; i < other.positions.size(); ++i) {
    positions.push_back(T * other.positions[i]);
    normals.push_back((T.linear() * other.normals[i]).normalized());
  }
  for (std::uint32_t index : other.indices) indices.push_back(base + index);
}

Eigen::AlignedBox3f TriangleMesh::bounds() const {
  Eigen::AlignedBox3f box;
  for (const auto& p : positions) box.extend(p);
  return box;
}

TriangleMesh make_box(const Eigen::Vector3d& size) {
  TriangleMesh m;
  const Eigen::Vector3f h = (0.5 * size).cast<float>();
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      const auto base = static_cast<std::uint32_t>(m.positions.size());
      for (int corner = 0; corner < 4; ++corner) {
        Eigen::Vector3f p;
        p[axis] = sign * h[axis];
        p[u] = ((corner == 1 || corner == 2) ? 1.f : -1.f) * h[u];
        p[v] = (corner >= 2 ? 1.f : -1.f) * h[v];
        m.positions.push_back(p);
        m.normals.push_back(n);
      }
      if (sign > 0) {
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      } else {
        m.indices.insert(m.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
      }
    }
  }
  return m;
}

namespace {

// A surface of revolution about z through the profile points (r, z) with normals (nr, nz).
TriangleMesh revolve(const std::vector<Eigen::Vector4f>& profile, int segments) {
  TriangleMesh m;
  const int rings = static_cast<int>(profile.size());
  for (int s = 0; s <= segments; ++s) {
    const float a = 2.f * static_cast<float>(M_PI) * s / segments;
    const float c = std::cos(a), sn = std::sin(a);
    for (const Eigen::Vector4f& p : profile) {
      m.positions.emplace_back(p[0] * c, p[0] * sn, p[1]);
      m.normals.push_back(Eigen::Vector3f(p[2] * c, p[2] * sn, p[3]).normalized());
    }
  }
  for (int s = 0; s < segments; ++s) {
    for (int r = 0; r + 1 < rings; ++r) {
      const auto a = static_cast<std::uint32_t>(s * rings + r);
      const auto b = static_cast<std::uint32_t>((s + 1) * rings + r);
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return m;
}

}  // namespace

TriangleMesh make_cylinder(double radius, double length, int segments) {
  const float r = static_cast<float>(radius), h = static_cast<float>(0.5 * length);
  // Duplicate rim points so that the side and the caps get their own normals.
  return revolve(
      {{0, -h, 0, -1}, {r, -h, 0, -1}, {r, -h, 1, 0}, {r, h, 1, 0}, {r, h, 0, 1}, {0, h, 0, 1}},
      segments);
}

TriangleMesh make_sphere(double radius, int segments, int rings) {
  std::vector<Eigen::Vector4f> profile;
  for (int i = 0; i <= rings; ++i) {
    const float a = static_cast<float>(-M_PI / 2 + M_PI * i / rings);
    profile.emplace_back(static_cast<float>(radius) * std::cos(a),
                         static_cast<float>(radius) * std::sin(a), std::cos(a), std::sin(a));
  }
  return revolve(profile, segments);
}

TriangleMesh make_capsule(double radius, double length, int segments, int rings) {
  std::vector<Eigen::Vector4f> profile;
  const float r = static_cast<float>(radius), h = static_cast<float>(0.5 * length);
  for (int i = 0; i <= rings; ++i) {  // bottom cap, then top cap
    const float a = static_cast<float>(-M_PI / 2 + M_PI / 2 * i / rings);
    profile.emplace_back(r * std::cos(a), -h + r * std::sin(a), std::cos(a), std::sin(a));
  }
  for (int i = 0; i <= rings; ++i) {
    const float a = static_cast<float>(M_PI / 2 * i / rings);
    profile.emplace_back(r * std::cos(a), h + r * std::sin(a), std::cos(a), std::sin(a));
  }
  return revolve(profile, segments);
}

TriangleMesh make_cone(double radius, double height, int segments) {
  const float r = static_cast<float>(radius), h = static_cast<float>(height);
  const float slant = std::hypot(r, h);
  return revolve(
      {{0, 0, 0, -1}, {r, 0, 0, -1}, {r, 0, h / slant, r / slant}, {0, h, h / slant, r / slant}},
      segments);
}

}  // namespace isoemp
