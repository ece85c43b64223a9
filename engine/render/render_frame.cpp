#include "render/render_frame.h"

#include <algorithm>
#include <cmath>

#include "kinematics/forward_kinematics.h"
#include "optim/problem.h"
#include "optim/snapshot.h"

namespace isoemp {

Eigen::Vector4f residual_color(double e, double red_at) {
  const float s = static_cast<float>(std::clamp(e / red_at, 0.0, 1.0));
  const Eigen::Vector4f green(0.10f, 0.70f, 0.25f, 1.0f), yellow(0.95f, 0.80f, 0.10f, 1.0f),
      red(0.85f, 0.10f, 0.10f, 1.0f);
  return s < 0.5f ? Eigen::Vector4f(green + (yellow - green) * (2 * s))
                  : Eigen::Vector4f(yellow + (red - yellow) * (2 * s - 1));
}

Eigen::AlignedBox3d RenderFrame::bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& line : lines) {
    for (const auto& p : line.points) box.extend(p);
  }
  for (const auto& o : obstacles) {
    if (o.type == Obstacle::Type::kPlane) continue;  // unbounded
    const double r =
        o.type == Obstacle::Type::kBox ? 0.5 * o.size.norm() : o.radius + 0.5 * o.length;
    box.extend(o.pose.translation() + Eigen::Vector3d::Constant(r));
    box.extend(o.pose.translation() - Eigen::Vector3d::Constant(r));
  }
  for (const auto& m : markers) box.extend(m.position);
  for (const auto& a : axes) box.extend(a.pose.translation());
  if (robot) {
    KinematicsWorkspace ws(*robot);
    for (const auto& pose : poses) {
      forward_kinematics(*robot, pose.q, ws);
      for (const ChainLink& link : robot->links()) {
        const Eigen::Isometry3d T = link_pose(ws, link);
        for (const LinkShape& s : link.visuals) {
          const double r = std::max({0.5 * s.size.norm(), s.radius + 0.5 * s.length, 0.05});
          const Eigen::Vector3d c = T * s.origin.translation();
          box.extend(c + Eigen::Vector3d::Constant(r));
          box.extend(c - Eigen::Vector3d::Constant(r));
        }
      }
    }
  }
  if (box.isEmpty()) box.extend(Eigen::Vector3d::Zero());
  return box;
}

std::vector<Eigen::Vector3d> RenderFrame::extent_points() const {
  std::vector<Eigen::Vector3d> points;
  const auto ball = [&points](const Eigen::Vector3d& c, double r) {  // its 6 extreme points
    for (int axis = 0; axis < 3; ++axis) {
      points.push_back(c + r * Eigen::Vector3d::Unit(axis));
      points.push_back(c - r * Eigen::Vector3d::Unit(axis));
    }
  };
  for (const auto& line : lines)
    points.insert(points.end(), line.points.begin(), line.points.end());
  for (const auto& o : obstacles) {
    if (o.type == Obstacle::Type::kPlane) continue;  // unbounded
    if (o.type == Obstacle::Type::kBox) {
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d unit((corner & 1) ? 0.5 : -0.5, (corner & 2) ? 0.5 : -0.5,
                                   (corner & 4) ? 0.5 : -0.5);
        points.push_back(o.pose * Eigen::Vector3d(unit.cwiseProduct(o.size)));
      }
    } else if (o.type == Obstacle::Type::kMesh) {
      ball(o.pose.translation(), 0.05);  // its file is not read here
    } else {
      const double half = o.type == Obstacle::Type::kSphere ? 0.0 : 0.5 * o.length;
      ball(o.pose * Eigen::Vector3d(0, 0, half), o.radius);
      ball(o.pose * Eigen::Vector3d(0, 0, -half), o.radius);
    }
  }
  for (const auto& m : markers) {
    ball(m.position, m.radius);
    if (m.arrow) points.push_back(m.position + *m.arrow);
  }
  for (const auto& a : axes) {
    points.push_back(a.pose.translation());
    for (int axis = 0; axis < 3; ++axis)
      points.push_back(a.pose * (a.length * Eigen::Vector3d::Unit(axis)));
  }
  if (robot) {
    KinematicsWorkspace ws(*robot);
    for (const auto& pose : poses) {
      forward_kinematics(*robot, pose.q, ws);
      for (const ChainLink& link : robot->links()) {
        const Eigen::Isometry3d T = link_pose(ws, link);
        for (const LinkShape& s : link.visuals) {
          // A ball around the shape (meshes: their origin, at least 5 cm).
          const double r = std::max({0.5 * s.size.norm(), std::hypot(s.radius, 0.5 * s.length),
                                     s.type == LinkShape::Type::kMesh ? 0.05 : 0.0});
          ball(T * s.origin.translation(), r);
        }
      }
    }
  }
  return points;
}

RenderFrame make_render_frame(const Problem& problem, const Snapshot& s,
                              const FrameOptions& options) {
  RenderFrame frame;
  frame.robot = problem.model;
  const int T = static_cast<int>(s.X_W.rows());

  RenderFrame::Polyline demo{{}, {Eigen::Vector4f(0.45f, 0.50f, 0.60f, 0.9f)}, 1.5f};
  RenderFrame::Polyline adapted{{}, {Eigen::Vector4f(0.10f, 0.25f, 0.70f, 1.0f)}, 4.0f};
  RenderFrame::Polyline reached{{}, {}, 2.5f};
  KinematicsWorkspace ws(*problem.model);
  for (int t = 0; t < T; ++t) {
    demo.points.push_back(s.T_WD * Eigen::Vector3d(problem.X_H.row(t).transpose()));
    adapted.points.push_back(s.X_W.row(t).transpose());
    forward_kinematics(*problem.model, s.q.row(t).transpose(), ws);
    reached.points.push_back(ws.end.translation());
    reached.colors.push_back(residual_color(s.e[t], options.residual_red_at));
  }
  frame.lines = {demo, adapted, reached};

  const double path_time =
      options.clock && options.time >= 0 ? options.clock->path_time(options.time) : options.time;
  const int at = path_time < 0
                     ? T - 1
                     : std::clamp(static_cast<int>(std::lround(path_time / problem.dt)), 0, T - 1);
  frame.poses.push_back({s.q.row(at).transpose(), 1.0f, {}});
  const CollisionWorld& world = problem.cost.world();
  if (world.has_robot()) {  // arm mode: links in collision are drawn red
    forward_kinematics(*problem.model, frame.poses.front().q, ws);
    std::vector<CollisionWorld::LinkClearance> clearances;
    world.link_clearances(ws, 0.0, clearances);
    for (const auto& c : clearances)
      frame.poses.front().highlighted_links.push_back(c.distance < 0.0);
  }
  for (int k = 0; k < options.ghosts; ++k) {
    const int t = options.ghosts == 1
                      ? 0
                      : static_cast<int>(std::lround(k * (T - 1.0) / (options.ghosts - 1)));
    frame.poses.push_back({s.q.row(t).transpose(), 0.25f, {}});
  }

  frame.obstacles = problem.cost.world().obstacles();
  for (const ViaPoint& via : problem.cost.via_points()) {
    RenderFrame::Marker m;
    m.position = via.position;
    if (via.speed) {
      // Along the adapted path's horizontal direction there, 0.1 m per m/s.
      const int t = problem.cost.step_at(via.time, T);
      const int a = std::max(t - 1, 0), b = std::min(t + 1, T - 1);
      Eigen::Vector3d d = (s.X_W.row(b) - s.X_W.row(a)).transpose();
      d.z() = 0.0;
      if (d.norm() > 1e-9) m.arrow = d.normalized() * (0.1 * *via.speed);
    }
    frame.markers.push_back(m);
  }
  frame.axes = {{Eigen::Isometry3d::Identity(), 0.25}, {s.T_WD, 0.15}};
  return frame;
}

}  // namespace isoemp
