#include "collision/collision_world.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include "common/error.h"

namespace isoemp {
namespace {

// Bullet rounds box corners by the collision margin; keep it negligible so distances are
// exact to well below a micrometre on faces and within it at corners.
constexpr double kBoxMargin = 1e-7;

btTransform to_bullet(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return btTransform(
      btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
      btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}

}  // namespace

struct CollisionWorld::Impl {
  // Spheres and capsules are queried through their core (a point, a segment) and the
  // radius subtracted: exact even deep inside, where EPA on the rounded shape would only
  // approximate the surface by a polytope.
  struct Entry {
    std::unique_ptr<btConvexShape> shape;
    double radius = 0.0;  // inflation of the core
    btTransform transform;
    Eigen::Vector3d aabb_min, aabb_max;
  };
  std::vector<Obstacle> obstacles;
  std::vector<Entry> entries;
  btSphereShape point{0.0};  // a point: zero radius, zero margin
};

CollisionWorld::CollisionWorld() : impl_(std::make_unique<Impl>()) {}
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

int CollisionWorld::add(const Obstacle& o) {
  std::unique_ptr<btConvexShape> shape;
  double radius = 0.0;
  const std::string what = "obstacle '" + o.name + "'";
  switch (o.type) {
    case Obstacle::Type::kSphere:
      if (!(o.radius > 0)) throw Error(what + ": radius must be > 0");
      shape = std::make_unique<btSphereShape>(0.0);
      radius = o.radius;
      break;
    case Obstacle::Type::kBox: {
      if (!(o.size.minCoeff() > 0)) throw Error(what + ": size must be > 0 in x, y and z");
      auto box = std::make_unique<btBoxShape>(
          btVector3(0.5 * o.size.x(), 0.5 * o.size.y(), 0.5 * o.size.z()));
      box->setMargin(kBoxMargin);
      shape = std::move(box);
      break;
    }
    case Obstacle::Type::kCapsule:
      if (!(o.radius > 0) || !(o.length >= 0)) {
        throw Error(what + ": capsule radius must be > 0 and length >= 0");
      }
      shape = std::make_unique<btCapsuleShapeZ>(0.0, o.length);
      radius = o.radius;
      break;
  }
  Impl::Entry entry;
  entry.transform = to_bullet(o.pose);
  btVector3 lo, hi;
  shape->getAabb(entry.transform, lo, hi);
  entry.radius = radius;
  entry.aabb_min = Eigen::Vector3d(lo.x(), lo.y(), lo.z()).array() - radius;
  entry.aabb_max = Eigen::Vector3d(hi.x(), hi.y(), hi.z()).array() + radius;
  entry.shape = std::move(shape);
  impl_->entries.push_back(std::move(entry));
  impl_->obstacles.push_back(o);
  return static_cast<int>(impl_->obstacles.size()) - 1;
}

const std::vector<Obstacle>& CollisionWorld::obstacles() const { return impl_->obstacles; }

CollisionWorld::Distance CollisionWorld::point_distance(const Eigen::Vector3d& p,
                                                        double cutoff) const {
  Distance best;
  btTransform at_point;
  at_point.setIdentity();
  at_point.setOrigin(btVector3(p.x(), p.y(), p.z()));
  for (size_t i = 0; i < impl_->entries.size(); ++i) {
    const Impl::Entry& e = impl_->entries[i];
    const Eigen::Vector3d outside = (e.aabb_min - p).cwiseMax(p - e.aabb_max).cwiseMax(0.0);
    const double bound = outside.norm();  // <= the true distance
    if (bound > cutoff || bound >= best.distance) continue;
    btVoronoiSimplexSolver simplex;
    btGjkEpaPenetrationDepthSolver epa;
    btGjkPairDetector gjk(&impl_->point, e.shape.get(), &simplex, &epa);
    btGjkPairDetector::ClosestPointInput input;
    input.m_transformA = at_point;
    input.m_transformB = e.transform;
    btPointCollector result;
    gjk.getClosestPoints(input, result, nullptr);
    if (!result.m_hasResult) continue;
    const double distance = result.m_distance - e.radius;
    if (distance < best.distance) {
      best.distance = distance;
      best.obstacle = static_cast<int>(i);
      const btVector3& c = result.m_pointInWorld;  // on B (the core or the box)
      Eigen::Vector3d closest(c.x(), c.y(), c.z());
      if (e.radius > 0.0) {
        const Eigen::Vector3d away = p - closest;
        const double n = away.norm();
        closest += e.radius * (n > 1e-12 ? Eigen::Vector3d(away / n) : Eigen::Vector3d::UnitZ());
      }
      best.closest = closest;
    }
  }
  return best;
}

}  // namespace isoemp
