#include "collision/collision_world.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include "common/error.h"
#include "geometry/mesh_file.h"
#include "kinematics/forward_kinematics.h"

namespace isoemp {
namespace {

// Bullet rounds boxes, cylinders and hulls by the collision margin; keep it negligible so
// distances are exact to well below a micrometre.
constexpr double kMargin = 1e-7;

btTransform to_bullet(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return btTransform(
      btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
      btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}

Eigen::Vector3d to_eigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

// A convex solid: a Bullet core shape inflated by `radius` (spheres: a point; capsules: a
// segment; everything else: itself with radius 0), placed at `local` in its owner's frame.
struct Convex {
  std::shared_ptr<btConvexShape> core;
  double radius = 0.0;
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extent = Eigen::Vector3d::Zero();  // of the local bounding box
  Eigen::Vector3d box_centre = Eigen::Vector3d::Zero();   // in the shape's own frame
};

Convex make_convex(std::shared_ptr<btConvexShape> core, double radius,
                   const Eigen::Isometry3d& local) {
  Convex c;
  c.core = std::move(core);
  c.radius = radius;
  c.local = local;
  btTransform identity;
  identity.setIdentity();
  btVector3 lo, hi;
  c.core->getAabb(identity, lo, hi);
  c.half_extent = 0.5 * (to_eigen(hi) - to_eigen(lo)) + Eigen::Vector3d::Constant(radius);
  c.box_centre = 0.5 * (to_eigen(hi) + to_eigen(lo));
  return c;
}

Convex sphere(double r, const Eigen::Isometry3d& local) {
  return make_convex(std::make_shared<btSphereShape>(0.0), r, local);
}
Convex capsule(double r, double length, const Eigen::Isometry3d& local) {
  return make_convex(std::make_shared<btCapsuleShapeZ>(0.0, length), r, local);
}
Convex box(const Eigen::Vector3d& size, const Eigen::Isometry3d& local) {
  auto shape =
      std::make_shared<btBoxShape>(btVector3(0.5 * size.x(), 0.5 * size.y(), 0.5 * size.z()));
  shape->setMargin(kMargin);
  return make_convex(shape, 0.0, local);
}
Convex cylinder(double r, double length, const Eigen::Isometry3d& local) {
  auto shape = std::make_shared<btCylinderShapeZ>(btVector3(r, r, 0.5 * length));
  shape->setMargin(kMargin);
  return make_convex(shape, 0.0, local);
}
Convex hull(const std::string& file, const Eigen::Vector3d& scale, const Eigen::Isometry3d& local) {
  const TriangleMesh mesh = load_mesh_file(file, scale);
  auto shape = std::make_shared<btConvexHullShape>();
  for (const auto& p : mesh.positions) shape->addPoint(btVector3(p.x(), p.y(), p.z()), false);
  shape->recalcLocalAabb();
  shape->optimizeConvexHull();
  shape->setMargin(kMargin);
  return make_convex(shape, 0.0, local);
}

// World bounding box of a convex at `pose` (already including its local placement).
Eigen::AlignedBox3d world_box(const Convex& c, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d centre = pose * c.box_centre;
  const Eigen::Vector3d half = pose.linear().cwiseAbs() * c.half_extent;
  return Eigen::AlignedBox3d(centre - half, centre + half);
}

double box_gap(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  const Eigen::Vector3d gap = (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(0.0);
  return gap.norm();
}

struct Pair {
  double distance;
  Eigen::Vector3d on_b;
};

// Signed distance between two convexes at world poses pa, pb.
Pair convex_distance(const Convex& a, const Eigen::Isometry3d& pa, const Convex& b,
                     const Eigen::Isometry3d& pb) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(a.core.get(), b.core.get(), &simplex, &epa);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = to_bullet(pa);
  input.m_transformB = to_bullet(pb);
  btPointCollector result;
  gjk.getClosestPoints(input, result, nullptr);
  if (!result.m_hasResult)
    return {std::numeric_limits<double>::infinity(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d on_b = to_eigen(result.m_pointInWorld);
  if (b.radius > 0.0) on_b += b.radius * to_eigen(result.m_normalOnBInWorld).normalized();
  return {result.m_distance - a.radius - b.radius, on_b};
}

// Signed distance of a convex to the half-space n . x <= offset (its lowest point along n).
Pair plane_distance(const Convex& a, const Eigen::Isometry3d& pa, const Obstacle& plane) {
  const Eigen::Vector3d n = plane.normal;
  const Eigen::Vector3d local_direction = pa.linear().transpose() * -n;
  const btVector3 support = a.core->localGetSupportingVertex(
      btVector3(local_direction.x(), local_direction.y(), local_direction.z()));
  const Eigen::Vector3d lowest = pa * to_eigen(support) - a.radius * n;
  const double d = n.dot(lowest) - plane.offset;
  return {d, lowest - d * n};
}

}  // namespace

struct CollisionWorld::Impl {
  std::vector<Obstacle> obstacles;
  std::vector<Convex> shapes;  // one per obstacle (planes: unused)
  std::vector<Eigen::AlignedBox3d> boxes;
  std::shared_ptr<const RobotModel> robot;
  std::vector<std::vector<Convex>> links;  // per ChainLink
  bool self_collision = false;
  Convex point = sphere(0.0, Eigen::Isometry3d::Identity());

  Pair obstacle_distance(size_t i, const Convex& a, const Eigen::Isometry3d& pa) const {
    if (obstacles[i].type == Obstacle::Type::kPlane) return plane_distance(a, pa, obstacles[i]);
    return convex_distance(a, pa, shapes[i], obstacles[i].pose);
  }
  double bound(size_t i, const Eigen::AlignedBox3d& box) const {
    if (obstacles[i].type == Obstacle::Type::kPlane) {
      // The box's lowest corner along the normal.
      const Eigen::Vector3d& n = obstacles[i].normal;
      const Eigen::Vector3d centre = box.center(), half = 0.5 * box.sizes();
      return std::max(0.0, n.dot(centre) - half.dot(n.cwiseAbs()) - obstacles[i].offset);
    }
    return box_gap(box, boxes[i]);
  }
};

CollisionWorld::CollisionWorld() : impl_(std::make_unique<Impl>()) {}
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

int CollisionWorld::add(const Obstacle& o) {
  const std::string what = "obstacle '" + o.name + "'";
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  Convex shape;
  switch (o.type) {
    case Obstacle::Type::kSphere:
      if (!(o.radius > 0)) throw Error(what + ": radius must be > 0");
      shape = sphere(o.radius, identity);
      break;
    case Obstacle::Type::kBox:
      if (!(o.size.minCoeff() > 0)) throw Error(what + ": size must be > 0 in x, y and z");
      shape = box(o.size, identity);
      break;
    case Obstacle::Type::kCapsule:
      if (!(o.radius > 0) || !(o.length >= 0))
        throw Error(what + ": capsule radius must be > 0 and length >= 0");
      shape = capsule(o.radius, o.length, identity);
      break;
    case Obstacle::Type::kMesh:
      if (!(o.scale.minCoeff() > 0)) throw Error(what + ": scale must be > 0");
      shape = hull(o.mesh, o.scale, identity);
      break;
    case Obstacle::Type::kPlane:
      if (!(o.normal.norm() > 0)) throw Error(what + ": the plane's normal must not be zero");
      break;
  }
  Obstacle stored = o;
  if (o.type == Obstacle::Type::kPlane) stored.normal.normalize();
  impl_->boxes.push_back(o.type == Obstacle::Type::kPlane ? Eigen::AlignedBox3d()
                                                          : world_box(shape, o.pose));
  impl_->shapes.push_back(std::move(shape));
  impl_->obstacles.push_back(stored);
  return static_cast<int>(impl_->obstacles.size()) - 1;
}

const std::vector<Obstacle>& CollisionWorld::obstacles() const { return impl_->obstacles; }

void CollisionWorld::set_robot(std::shared_ptr<const RobotModel> robot, bool capsules,
                               bool self_collision) {
  impl_->links.clear();
  for (const ChainLink& link : robot->links()) {
    std::vector<Convex> shapes;
    for (const LinkShape& s : link.collisions) {
      switch (s.type) {
        case LinkShape::Type::kBox:
          shapes.push_back(box(s.size, s.origin));
          break;
        case LinkShape::Type::kCylinder:
          shapes.push_back(capsules ? capsule(s.radius, s.length, s.origin)
                                    : cylinder(s.radius, s.length, s.origin));
          break;
        case LinkShape::Type::kSphere:
          shapes.push_back(sphere(s.radius, s.origin));
          break;
        case LinkShape::Type::kMesh:
          shapes.push_back(hull(s.mesh, s.scale, s.origin));
          break;
      }
    }
    impl_->links.push_back(std::move(shapes));
  }
  impl_->robot = std::move(robot);
  impl_->self_collision = self_collision;
}

bool CollisionWorld::has_robot() const { return impl_->robot != nullptr; }
int CollisionWorld::link_count() const { return static_cast<int>(impl_->links.size()); }

CollisionWorld::Distance CollisionWorld::point_distance(const Eigen::Vector3d& p,
                                                        double cutoff) const {
  Distance best;
  const Eigen::Isometry3d at(Eigen::Translation3d{p});
  const Eigen::AlignedBox3d here(p, p);
  for (size_t i = 0; i < impl_->obstacles.size(); ++i) {
    const double bound = impl_->bound(i, here);  // <= the true distance
    if (bound > cutoff || bound >= best.distance) continue;
    const Pair d = impl_->obstacle_distance(i, impl_->point, at);
    if (d.distance < best.distance) best = {d.distance, static_cast<int>(i), d.on_b};
  }
  return best;
}

void CollisionWorld::link_clearances(const KinematicsWorkspace& ws, double cutoff,
                                     std::vector<LinkClearance>& out) const {
  const auto& links = impl_->robot->links();
  const size_t L = impl_->links.size();
  out.assign(L, LinkClearance{});
  // World poses and boxes of every shape, once; the scratch is per thread so that this hot
  // path (every step of every roll-out) does not allocate.
  thread_local std::vector<std::vector<std::pair<Eigen::Isometry3d, Eigen::AlignedBox3d>>> placed;
  placed.resize(L);
  for (size_t l = 0; l < L; ++l) {
    placed[l].clear();
    if (links[l].joint < 0 && !impl_->self_collision) continue;  // never checked
    const Eigen::Isometry3d T = link_pose(ws, links[l]);
    for (const Convex& c : impl_->links[l]) {
      // Composed by hand: Eigen's Isometry3d product multiplies full 4x4 matrices.
      Eigen::Isometry3d pose;
      pose.linear().noalias() = T.linear() * c.local.linear();
      pose.translation().noalias() = T.linear() * c.local.translation() + T.translation();
      pose.makeAffine();
      placed[l].push_back({pose, world_box(c, pose)});
    }
  }
  for (size_t l = 0; l < L; ++l) {
    // Links fixed to the base cannot move: their contact with a table or a mount is by design.
    if (links[l].joint < 0) continue;
    for (size_t k = 0; k < impl_->links[l].size(); ++k) {
      const auto& [pose, box] = placed[l][k];
      for (size_t i = 0; i < impl_->obstacles.size(); ++i) {
        const double bound = impl_->bound(i, box);
        if (bound > cutoff || bound >= out[l].distance) continue;
        const Pair d = impl_->obstacle_distance(i, impl_->links[l][k], pose);
        if (d.distance < out[l].distance) out[l] = {d.distance, static_cast<int>(i), -1};
      }
      if (!impl_->self_collision) continue;
      for (size_t m = l + 1; m < L; ++m) {
        // Links riding on the same or neighbouring joints touch by design.
        if (std::abs(links[l].joint - links[m].joint) <= 1) continue;
        for (size_t j = 0; j < impl_->links[m].size(); ++j) {
          const auto& [other_pose, other_box] = placed[m][j];
          const double bound = box_gap(box, other_box);
          if (bound > cutoff || (bound >= out[l].distance && bound >= out[m].distance)) continue;
          const Pair d = convex_distance(impl_->links[l][k], pose, impl_->links[m][j], other_pose);
          if (d.distance < out[l].distance) out[l] = {d.distance, -1, static_cast<int>(m)};
          if (d.distance < out[m].distance) out[m] = {d.distance, -1, static_cast<int>(l)};
        }
      }
    }
  }
}

}  // namespace isoemp
