#include "collision/collision_world.h"

#include <algorithm>
#include <cmath>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include "collision/closed_form_distance.h"
#include "common/error.h"
#include "geometry/mesh_file.h"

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
  // Which closed forms apply (closed_form_distance.h); kOther always goes through Bullet.
  enum class Kind { kPoint, kSegment, kBox, kOther };
  std::shared_ptr<btConvexShape> core;
  Kind kind = Kind::kOther;
  double radius = 0.0;
  double half_length = 0.0;  // kSegment: along local z
  // kBox: Bullet's box is this smaller one rounded by kMargin; the closed forms use the same.
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extent = Eigen::Vector3d::Zero();  // of the local bounding box
  Eigen::Vector3d box_centre = Eigen::Vector3d::Zero();   // in the shape's own frame
};

Convex make_convex(std::shared_ptr<btConvexShape> core, double radius,
                   const Eigen::Isometry3d& local, Convex::Kind kind = Convex::Kind::kOther) {
  Convex c;
  c.core = std::move(core);
  c.kind = kind;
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
  return make_convex(std::make_shared<btSphereShape>(0.0), r, local, Convex::Kind::kPoint);
}
Convex capsule(double r, double length, const Eigen::Isometry3d& local) {
  Convex c =
      make_convex(std::make_shared<btCapsuleShapeZ>(0.0, length), r, local, Convex::Kind::kSegment);
  c.half_length = 0.5 * length;
  return c;
}
Convex box(const Eigen::Vector3d& size, const Eigen::Isometry3d& local) {
  auto shape =
      std::make_shared<btBoxShape>(btVector3(0.5 * size.x(), 0.5 * size.y(), 0.5 * size.z()));
  shape->setMargin(kMargin);
  Convex c = make_convex(shape, 0.0, local, Convex::Kind::kBox);
  c.half_size = 0.5 * size - Eigen::Vector3d::Constant(kMargin);
  return c;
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
  // Bullet inflates a hull by its margin (a box keeps it inside): a radius of -kMargin puts
  // the surface back on the mesh, where the same box as a primitive has it.
  return make_convex(shape, -kMargin, local);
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

// A convex placed in W: the ends of its core (a point: a == b) and, only when a query needs
// them (boxes, planes, Bullet), its pose and its world bounding box. The closed forms read a
// point's or a segment's ends alone: most link shapes placed are never posed.
struct Placed {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d* owner = nullptr;  // the frame pose is composed from, until posed
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  Eigen::AlignedBox3d box;
  bool posed = false;
  bool boxed = false;
  bool unrotated = false;  // posed, and its rotation exactly the identity (obstacles only)
};

// p in the frame of `at`'s pose: R^T (p - t), or p - t when R is the identity (the same
// values: each product by 1 or 0 and each sum with 0 is exact).
Eigen::Vector3d to_local(const Placed& at, const Eigen::Vector3d& p) {
  if (at.unrotated) return p - at.pose.translation();
  return at.pose.linear().transpose() * (p - at.pose.translation());
}

// x * y, composed by hand: Eigen's Isometry3d product multiplies full 4x4 matrices.
Eigen::Isometry3d compose(const Eigen::Isometry3d& x, const Eigen::Isometry3d& y) {
  Eigen::Isometry3d xy;
  xy.linear().noalias() = x.linear() * y.linear();
  xy.translation().noalias() = x.linear() * y.translation() + x.translation();
  xy.makeAffine();
  return xy;
}

bool rounded(const Convex& c) {
  return c.kind == Convex::Kind::kPoint || c.kind == Convex::Kind::kSegment;
}

const Eigen::Isometry3d& pose_of(const Convex& c, Placed& at) {
  if (!at.posed) {
    at.pose = compose(*at.owner, c.local);
    at.posed = true;
  }
  return at.pose;
}

// c at `owner`, which must outlive `out` unless c is posed at once (all but points and
// segments are). The ends are compose()'s translation and axis, term for term: the same bits.
void place(const Convex& c, const Eigen::Isometry3d& owner, Placed& out) {
  out.owner = &owner;
  out.posed = false;
  out.boxed = false;
  out.unrotated = false;
  if (!rounded(c)) {
    out.a = out.b = pose_of(c, out).translation();
    return;
  }
  out.a.noalias() = owner.linear() * c.local.translation() + owner.translation();
  out.b = out.a;
  if (c.kind == Convex::Kind::kSegment) {
    const Eigen::Vector3d axis = c.half_length * (owner.linear() * c.local.linear().col(2));
    out.a -= axis;
    out.b += axis;
  }
}

const Eigen::AlignedBox3d& box_of(const Convex& c, Placed& at) {
  if (!at.boxed) {
    at.box = world_box(c, pose_of(c, at));
    at.boxed = true;
  }
  return at.box;
}

// The signed distance of two placed convexes by closed forms, or NaN where none applies
// (shapes other than points, segments and boxes; two rounded cores that touch, whose depth
// needs EPA). Inflating both shapes by radii shifts their signed distance by the radii.
double closed_form(const Convex& a, const Placed& pa, const Convex& b, const Placed& pb) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  if (rounded(a) && rounded(b)) {
    const double core = segment_segment_distance(pa.a, pa.b, pb.a, pb.b);
    return core > 0.0 ? core - a.radius - b.radius : kNone;
  }
  const bool a_in_box = rounded(a) && b.kind == Convex::Kind::kBox;
  if (!a_in_box && !(rounded(b) && a.kind == Convex::Kind::kBox)) return kNone;
  const Convex& r = a_in_box ? a : b;
  const Placed& pr = a_in_box ? pa : pb;
  const Convex& box = a_in_box ? b : a;
  const Placed& pbox = a_in_box ? pb : pa;
  const Eigen::Vector3d from = to_local(pbox, pr.a);  // boxes are posed when placed
  if (r.kind == Convex::Kind::kPoint)
    return point_box_distance(from, box.half_size) - kMargin - r.radius;
  const Eigen::Vector3d to = to_local(pbox, pr.b);
  const double core = segment_box_distance(from, to, box.half_size);
  const double signed_core = core > 0.0 ? core : -segment_box_depth(from, to, box.half_size);
  return signed_core - kMargin - r.radius;
}

// An obstacle's world box by its centre and half sizes, as the links' cull reads it at every
// step (AlignedBox3d's centre and sizes would be computed again each time).
struct CullBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  bool culls = false;  // planes are unbounded: never culled by a box
};

// The squared distance from p to the box: compared with a squared radius, no square root.
double squared_gap(const CullBox& box, const Eigen::Vector3d& p) {
  const Eigen::Vector3d gap = ((p - box.centre).cwiseAbs() - box.half).cwiseMax(0.0);
  return gap.squaredNorm();
}

// A PathCull's slack is kept this much short of the bounds it comes from, for their rounding.
constexpr double kSlackRounding = 1e-9;

}  // namespace

// A robot link's shapes and a sphere around them all, in the frame the link rides on: one
// test against each obstacle rules it out for the whole link before any shape is placed.
struct LinkGeometry {
  std::vector<Convex> shapes;  // in the frame of the link's joint (or the base)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
  size_t first = 0;  // index of its first shape in the per-query scratch
};

struct CollisionWorld::Impl {
  std::vector<Obstacle> obstacles;
  std::vector<Convex> shapes;  // one per obstacle (planes: unused)
  std::vector<Placed> placed;  // the same in W (planes: unused)
  std::vector<Eigen::AlignedBox3d> boxes;
  std::vector<CullBox> cull_boxes;  // the same boxes for the links' cull
  std::shared_ptr<const RobotModel> robot;
  std::vector<LinkGeometry> links;  // per ChainLink
  // The links a query checks (with shapes, and moving unless self-collision is on): each with
  // the joint it rides on (-1: the base) and its bounding sphere's centre in that frame, copied
  // from `links` so that every step's first pass reads one short array.
  struct CheckedLink {
    size_t link;
    int joint;
    Eigen::Vector3d centre;
    // Wherever the joints turn, the centre stays within `reach` of `pivot` (in the base): so
    // the sphere is never nearer to any obstacle than `floor` (infinity: no obstacles), nor
    // to obstacle i than floors[link * obstacles + i].
    Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
    double reach = std::numeric_limits<double>::infinity();
    double floor = -std::numeric_limits<double>::infinity();
  };
  std::vector<CheckedLink> checked;
  std::vector<double> floors;
  size_t link_shape_count = 0;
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

  // Each checked link's floor, when the obstacles or the robot change. With self-collision
  // every link is placed at every step, for its pairs.
  void update_floors() {
    const size_t O = obstacles.size();
    floors.assign(links.size() * O, -std::numeric_limits<double>::infinity());
    for (CheckedLink& c : checked) {
      const bool bounded = !self_collision && std::isfinite(c.reach);
      c.floor = bounded ? std::numeric_limits<double>::infinity()
                        : -std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < O && bounded; ++i) {
        const double floor =
            point_bound(i, c.pivot) - c.reach - links[c.link].radius - kSlackRounding;
        floors[c.link * O + i] = floor;
        c.floor = std::min(c.floor, floor);
      }
    }
  }

  // A lower bound on the signed distance from p to obstacle i; exact but for meshes.
  double point_bound(size_t i, const Eigen::Vector3d& p) const {
    const Obstacle& o = obstacles[i];
    switch (o.type) {
      case Obstacle::Type::kPlane:
        return o.normal.dot(p) - o.offset;
      case Obstacle::Type::kSphere:
        return (p - placed[i].a).norm() - shapes[i].radius;
      case Obstacle::Type::kCapsule:
        return point_segment_distance(p, placed[i].a, placed[i].b) - shapes[i].radius;
      case Obstacle::Type::kBox:
        return point_box_distance(to_local(placed[i], p), shapes[i].half_size) - kMargin;
      case Obstacle::Type::kMesh:
        break;
    }
    // Inside the hull's box nothing bounds the depth.
    const double gap = box_gap(Eigen::AlignedBox3d(p, p), boxes[i]);
    return gap > 0.0 ? gap : -std::numeric_limits<double>::infinity();
  }

  // The signed distance of a placed link shape to obstacle i, or infinity when its bounding
  // box shows it farther than `cutoff` or not nearer than `best`.
  double shape_distance(size_t i, const Convex& c, Placed& at, double cutoff, double best) const {
    const Obstacle& o = obstacles[i];
    if (o.type == Obstacle::Type::kPlane) {
      if (rounded(c)) return std::min(o.normal.dot(at.a), o.normal.dot(at.b)) - o.offset - c.radius;
      return plane_distance(c, at.pose, o).distance;
    }
    const double exact = closed_form(c, at, shapes[i], placed[i]);
    if (!std::isnan(exact)) return exact;
    const double gap = box_gap(box_of(c, at), boxes[i]);
    if (gap > cutoff || gap >= best) return std::numeric_limits<double>::infinity();
    return convex_distance(c, pose_of(c, at), shapes[i], o.pose).distance;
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
  CullBox cull;
  if (o.type != Obstacle::Type::kPlane) {
    cull = {impl_->boxes.back().center(), 0.5 * impl_->boxes.back().sizes(), true};
  }
  impl_->cull_boxes.push_back(cull);
  Placed placed;
  if (o.type != Obstacle::Type::kPlane) {
    place(shape, o.pose, placed);
    pose_of(shape, placed);  // o is the caller's
    placed.owner = nullptr;
    placed.unrotated = placed.pose.linear().isIdentity(0.0);
  }
  impl_->placed.push_back(placed);
  impl_->shapes.push_back(std::move(shape));
  impl_->obstacles.push_back(stored);
  impl_->update_floors();
  return static_cast<int>(impl_->obstacles.size()) - 1;
}

const std::vector<Obstacle>& CollisionWorld::obstacles() const { return impl_->obstacles; }

void CollisionWorld::set_robot(std::shared_ptr<const RobotModel> robot, bool capsules,
                               bool self_collision) {
  impl_->links.clear();
  impl_->link_shape_count = 0;
  for (const ChainLink& link : robot->links()) {
    LinkGeometry g;
    for (const LinkShape& s : link.collisions) {
      // Placed in the frame the link rides on (its joint's, or the base's): one product less
      // per link and query.
      const Eigen::Isometry3d origin = compose(link.offset, s.origin);
      switch (s.type) {
        case LinkShape::Type::kBox:
          g.shapes.push_back(box(s.size, origin));
          break;
        case LinkShape::Type::kCylinder:
          g.shapes.push_back(capsules ? capsule(s.radius, s.length, origin)
                                      : cylinder(s.radius, s.length, origin));
          break;
        case LinkShape::Type::kSphere:
          g.shapes.push_back(sphere(s.radius, origin));
          break;
        case LinkShape::Type::kMesh:
          g.shapes.push_back(hull(s.mesh, s.scale, origin));
          break;
      }
    }
    // The bounding sphere: centred on the shapes' joint box, reaching each shape's far end.
    Eigen::AlignedBox3d all;
    for (const Convex& c : g.shapes) all.extend(world_box(c, c.local));
    if (!g.shapes.empty()) g.centre = all.center();
    const Eigen::Isometry3d joint_frame = Eigen::Isometry3d::Identity();
    for (const Convex& c : g.shapes) {
      Placed at;
      place(c, joint_frame, at);
      const double reach =
          rounded(c) ? std::max((at.a - g.centre).norm(), (at.b - g.centre).norm()) + c.radius
                     : (c.local * c.box_centre - g.centre).norm() + c.half_extent.norm();
      g.radius = std::max(g.radius, reach);
    }
    g.first = impl_->link_shape_count;
    impl_->link_shape_count += g.shapes.size();
    impl_->links.push_back(std::move(g));
  }
  impl_->checked.clear();
  const std::vector<Joint>& joints = robot->joints();
  for (size_t l = 0; l < impl_->links.size(); ++l) {
    const int joint = robot->links()[l].joint;
    if (impl_->links[l].shapes.empty() || (joint < 0 && !self_collision)) continue;
    Impl::CheckedLink checked{l, joint, impl_->links[l].centre};
    // Joint j turning keeps a point on its axis and moves the rest on circles about it: a
    // ball in j's frame sweeps the ball about its centre's foot on the axis, wider by the
    // centre's distance from the axis. From the link's joint down to the base, any angle.
    Eigen::Vector3d pivot = checked.centre;
    double reach = 0.0;
    for (int j = joint; j >= 0; --j) {
      const Joint& turning = joints[static_cast<size_t>(j)];
      if (!turning.is_revolute()) {  // a slide may go beyond its limits in a user's q
        reach = std::numeric_limits<double>::infinity();
        break;
      }
      const Eigen::Vector3d foot = pivot.dot(turning.axis) * turning.axis;
      reach += (pivot - foot).norm();
      pivot = turning.origin * foot;
    }
    checked.pivot = pivot;
    checked.reach = joint >= 0 ? reach : 0.0;
    impl_->checked.push_back(checked);
  }
  impl_->robot = std::move(robot);
  impl_->self_collision = self_collision;
  impl_->update_floors();
}

bool CollisionWorld::has_robot() const { return impl_->robot != nullptr; }
int CollisionWorld::link_count() const { return static_cast<int>(impl_->links.size()); }

CollisionWorld::Distance CollisionWorld::point_distance(const Eigen::Vector3d& p,
                                                        double cutoff) const {
  return distance_at(p, cutoff, nullptr);
}

CollisionWorld::Distance CollisionWorld::point_distance(const Eigen::Vector3d& p, double cutoff,
                                                        PathCull& along) const {
  return distance_at(p, cutoff, &along);
}

CollisionWorld::Distance CollisionWorld::distance_at(const Eigen::Vector3d& p, double cutoff,
                                                     PathCull* along) const {
  Distance best;
  // As for links (clearances_at): the bounds are 1-Lipschitz in p.
  if (along != nullptr && along->still_clear(0, 1, p)) return best;
  double* slack = along != nullptr ? &along->slack_[0] : nullptr;
  const Eigen::Isometry3d at(Eigen::Translation3d{p});
  const Eigen::AlignedBox3d here(p, p);
  for (size_t i = 0; i < impl_->obstacles.size(); ++i) {
    const double bound = impl_->bound(i, here);  // <= the true distance
    if (slack) *slack = std::min(*slack, bound - cutoff - kSlackRounding);
    if (bound > cutoff || bound >= best.distance) continue;
    const Pair d = impl_->obstacle_distance(i, impl_->point, at);
    if (d.distance < best.distance) best = {d.distance, static_cast<int>(i), d.on_b};
  }
  return best;
}

void CollisionWorld::link_clearances(const KinematicsWorkspace& ws, double cutoff,
                                     std::vector<LinkClearance>& out) const {
  link_clearances(ws.joint_frames.data(), cutoff, out);
}

void CollisionWorld::link_clearances(const Eigen::Isometry3d* joint_frames, double cutoff,
                                     std::vector<LinkClearance>& out) const {
  clearances_at(joint_frames, cutoff, out, nullptr);
}

void CollisionWorld::link_clearances(const Eigen::Isometry3d* joint_frames, double cutoff,
                                     std::vector<LinkClearance>& out, PathCull& along) const {
  clearances_at(joint_frames, cutoff, out, &along);
}

void CollisionWorld::clearances_at(const Eigen::Isometry3d* joint_frames, double cutoff,
                                   std::vector<LinkClearance>& out, PathCull* along) const {
  const Impl& w = *impl_;
  const auto& links = w.robot->links();
  const size_t L = w.links.size(), O = w.obstacles.size();
  out.resize(L);
  std::fill(out.begin(), out.end(), LinkClearance{});  // inline, where assign() was a call
  // Per-thread scratch, so that this hot path (every step of every roll-out) does not
  // allocate: the placed shapes, each link's bounding-sphere centre in W and its lower bound
  // on the distance to each obstacle (infinity where the obstacle is beyond the cutoff).
  struct Scratch {
    std::vector<Placed> placed;
    std::vector<Eigen::Vector3d> centres;
    std::vector<int> to_bound;  // the links whose bounds this step computes, in order
    std::vector<char> is_placed;
    std::vector<double> near;
  };
  thread_local Scratch scratch;
  Scratch& s = scratch;
  s.centres.resize(L);
  s.to_bound.clear();
  // Along a path (without self-collision, whose pairs move with every link): each link's
  // bounds are 1-Lipschitz in its sphere's centre, so a link that was clear of every obstacle
  // by more than the cutoff stays so while its centre is nearer than that to where it was
  // bounded (90 % of golf_lwr4_arm's link steps). The centres come first, so that the links still
  // clear cost nothing more, and a step where all are ends there.
  const bool cull_along = along != nullptr && !w.self_collision;
  static const Eigen::Isometry3d kBase = Eigen::Isometry3d::Identity();
  if (cull_along) along->size_for(L);
  for (const Impl::CheckedLink& checked : w.checked) {
    // Never within the cutoff (the golf arm's two links nearest the base): nothing to check.
    if (checked.floor > cutoff) continue;
    const Eigen::Isometry3d& T = checked.joint >= 0 ? joint_frames[checked.joint] : kBase;
    Eigen::Vector3d& centre = s.centres[checked.link];
    centre.noalias() = T.linear() * checked.centre + T.translation();
    if (cull_along && along->still_clear(checked.link, centre)) continue;
    s.to_bound.push_back(static_cast<int>(checked.link));
  }
  if (s.to_bound.empty()) return;
  s.placed.resize(w.link_shape_count);
  s.is_placed.assign(L, 0);
  s.near.resize(L * O);
  for (const int link : s.to_bound) {
    const size_t l = static_cast<size_t>(link);
    const LinkGeometry& g = w.links[l];
    const bool moves = links[l].joint >= 0;
    const Eigen::Isometry3d& T = moves ? joint_frames[links[l].joint] : kBase;
    const Eigen::Vector3d& centre = s.centres[l];
    double* slack = cull_along ? &along->slack_[l] : nullptr;
    bool needed = w.self_collision;
    if (moves) {
      double* near = s.near.data() + l * O;
      const double reach = g.radius + cutoff + kMargin;
      double culled_gap_sq = std::numeric_limits<double>::infinity();
      const double* floor = w.floors.data() + l * O;
      for (size_t i = 0; i < O; ++i) {
        if (floor[i] > cutoff) {  // never within the cutoff of this one (the head, for the arm)
          near[i] = std::numeric_limits<double>::infinity();
          continue;
        }
        // A link sphere clear of the obstacle's world box by more than the cutoff is never
        // checked against it: known from a squared distance, without the exact bound's
        // rotation and square root (most links at most steps, in arm mode's hot path).
        if (w.cull_boxes[i].culls) {
          const double gap_sq = squared_gap(w.cull_boxes[i], centre);
          if (reach >= 0.0 && gap_sq > reach * reach) {
            near[i] = std::numeric_limits<double>::infinity();
            culled_gap_sq = std::min(culled_gap_sq, gap_sq);
            continue;
          }
        }
        near[i] = w.point_bound(i, centre) - g.radius;  // <= each shape's distance
        needed = needed || near[i] <= cutoff;
        if (slack) *slack = std::min(*slack, near[i] - cutoff - kSlackRounding);
      }
      // The culled obstacles' slack from the nearest one's gap: the square root is monotonic.
      if (slack && culled_gap_sq < std::numeric_limits<double>::infinity())
        *slack = std::min(*slack, std::sqrt(culled_gap_sq) - reach - kSlackRounding);
    }
    if (!needed) continue;
    for (size_t k = 0; k < g.shapes.size(); ++k) place(g.shapes[k], T, s.placed[g.first + k]);
    s.is_placed[l] = 1;
  }
  // Pairs in a fixed order (shape by shape, obstacles then other links). A link's first
  // penetration found ends its search: bounds cannot rank penetrations.
  for (const int link : s.to_bound) {
    const size_t l = static_cast<size_t>(link);
    // Links fixed to the base cannot move: their contact with a table or a mount is by design.
    if (links[l].joint < 0 || !s.is_placed[l]) continue;
    const LinkGeometry& g = w.links[l];
    for (size_t k = 0; k < g.shapes.size(); ++k) {
      Placed& at = s.placed[g.first + k];
      const double* near = s.near.data() + l * O;
      for (size_t i = 0; i < O && !(out[l].distance < 0.0); ++i) {
        if (near[i] > cutoff || near[i] >= out[l].distance) continue;
        const double d = w.shape_distance(i, g.shapes[k], at, cutoff, out[l].distance);
        if (d < out[l].distance) out[l] = {d, static_cast<int>(i), -1};
      }
      if (!w.self_collision) continue;
      for (size_t m = l + 1; m < L; ++m) {
        // Links riding on the same or neighbouring joints touch by design.
        if (!s.is_placed[m] || std::abs(links[l].joint - links[m].joint) <= 1) continue;
        if (out[l].distance < 0.0 && out[m].distance < 0.0) continue;
        const LinkGeometry& h = w.links[m];
        const double apart = (s.centres[l] - s.centres[m]).norm() - g.radius - h.radius;
        if (apart > cutoff || (apart >= out[l].distance && apart >= out[m].distance)) continue;
        for (size_t j = 0; j < h.shapes.size(); ++j) {
          Placed& other = s.placed[h.first + j];
          double d = closed_form(g.shapes[k], at, h.shapes[j], other);
          if (std::isnan(d)) {
            const double gap = box_gap(box_of(g.shapes[k], at), box_of(h.shapes[j], other));
            if (gap > cutoff || (gap >= out[l].distance && gap >= out[m].distance)) continue;
            d = convex_distance(g.shapes[k], pose_of(g.shapes[k], at), h.shapes[j],
                                pose_of(h.shapes[j], other))
                    .distance;
          }
          if (d < out[l].distance) out[l] = {d, -1, static_cast<int>(m)};
          if (d < out[m].distance) out[m] = {d, -1, static_cast<int>(l)};
        }
      }
    }
  }
}

}  // namespace isoemp
