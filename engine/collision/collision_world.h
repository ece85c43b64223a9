#pragma once

#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "collision/obstacle.h"
#include "kinematics/kinematics_workspace.h"
#include "kinematics/robot_model.h"

namespace isoemp {

// Obstacles and (optionally) the robot's link collision shapes as Bullet convex shapes (kept
// inside the .cpp), with exact signed-distance queries: spheres and capsules through their
// cores (a point, a segment) plus the radius; closed forms between those cores, boxes and
// planes (closed_form_distance.h), Bullet's GJK and EPA for cylinders and meshes. Boxes have
// their edges rounded by 0.1 um, as Bullet's. Queries are const and thread-safe.
class CollisionWorld {
 public:
  // The signed distance of a point or shape to the nearest obstacle [m], and that obstacle.
  struct Distance {
    double distance = std::numeric_limits<double>::infinity();  // < 0: penetration depth
    int obstacle = -1;                                          // -1: none within cutoff
    Eigen::Vector3d closest = Eigen::Vector3d::Zero();          // on the obstacle surface
  };
  // The clearance of one robot link at one configuration.
  struct LinkClearance {
    double distance = std::numeric_limits<double>::infinity();
    int obstacle = -1;    // the nearest obstacle, or -1
    int other_link = -1;  // or the nearest non-adjacent link (self-collision)
  };

  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  // Throws Error for a non-positive dimension or an unreadable mesh.
  int add(const Obstacle& obstacle);
  const std::vector<Obstacle>& obstacles() const;

  // The robot's links as their URDF collision shapes (boxes, cylinders, spheres, meshes as
  // convex hulls); with `capsules`, each cylinder becomes the capsule around it (cheaper and
  // smoother). `self_collision` also checks links that share no joint.
  void set_robot(std::shared_ptr<const RobotModel> robot, bool capsules = false,
                 bool self_collision = false);
  bool has_robot() const;
  int link_count() const;

  // Signed distance from point p to the nearest obstacle surface. Obstacles whose bounding
  // box lies farther than `cutoff` are skipped without the exact query.
  Distance point_distance(const Eigen::Vector3d& p,
                          double cutoff = std::numeric_limits<double>::infinity()) const;

  // For each link of the robot (ChainLink order) at the kinematics in ws, its clearance to
  // the obstacles (and other links with self-collision). Exact below `cutoff`; above it a
  // link may report infinity (its bounding sphere or its shapes' boxes farther than
  // `cutoff`, or no turn of the joints able to bring it that near) or an exact distance. The first
  // penetration found (shapes in URDF order, obstacles in scene order) ends a link's search. Links
  // fixed to the base (which no motion can move) are not checked.
  void link_clearances(const KinematicsWorkspace& ws, double cutoff,
                       std::vector<LinkClearance>& out) const;
  // The same from the joints' frames alone (joint_frames[i]: joint i's frame in the base, as
  // KinematicsWorkspace::joint_frames), e.g. one step of the frames an IK tracking kept.
  void link_clearances(const Eigen::Isometry3d* joint_frames, double cutoff,
                       std::vector<LinkClearance>& out) const;

  // What one step of a path tells the next (the same answers, fewer bounds computed): where
  // each link (or the point) was last bounded and how far from there it may move before it
  // can come within the cutoff of any obstacle. A link whose bounding sphere (a point) is still
  // nearer than that is not checked. start() before each path; the cutoff must stay the same
  // along it, and one PathCull serves either links or a point.
  class PathCull {
   public:
    void start() { slack_.clear(); }

   private:
    friend class CollisionWorld;
    // Whether item i of n (links, or 1 for a point), its centre now at c, is still clear;
    // if not, c becomes where it is bounded, and its slack is left at infinity to be lowered.
    // Inline: every link of every step of arm mode asks.
    bool still_clear(size_t i, size_t n, const Eigen::Vector3d& c) {
      size_for(n);
      return still_clear(i, c);
    }
    // A path's first step makes room for n items, none of them bounded yet.
    void size_for(size_t n) {
      if (slack_.size() != n) {
        slack_.assign(n, -std::numeric_limits<double>::infinity());
        centres_.assign(n, Eigen::Vector3d::Zero());
      }
    }
    // still_clear once size_for(n) has run at this step.
    bool still_clear(size_t i, const Eigen::Vector3d& c) {
      if (slack_[i] > 0.0 && (c - centres_[i]).squaredNorm() < slack_[i] * slack_[i]) return true;
      centres_[i] = c;
      slack_[i] = std::numeric_limits<double>::infinity();
      return false;
    }

    std::vector<Eigen::Vector3d> centres_;  // each link's sphere centre where it was bounded
    std::vector<double> slack_;             // metres it may move from there
  };
  // link_clearances at the next step of the path `along` follows.
  void link_clearances(const Eigen::Isometry3d* joint_frames, double cutoff,
                       std::vector<LinkClearance>& out, PathCull& along) const;
  // point_distance at the next point of the path `along` follows.
  Distance point_distance(const Eigen::Vector3d& p, double cutoff, PathCull& along) const;

 private:
  void clearances_at(const Eigen::Isometry3d* joint_frames, double cutoff,
                     std::vector<LinkClearance>& out, PathCull* along) const;
  Distance distance_at(const Eigen::Vector3d& p, double cutoff, PathCull* along) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isoemp
