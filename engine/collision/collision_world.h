#pragma once

#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "collision/obstacle.h"

namespace isoemp {

// Obstacles as Bullet collision shapes (kept inside the .cpp) and exact signed-distance
// queries against them. Queries are const and thread-safe.
class CollisionWorld {
 public:
  struct Distance {
    double distance = std::numeric_limits<double>::infinity();  // < 0: penetration depth
    int obstacle = -1;                                          // -1: none within cutoff
    Eigen::Vector3d closest = Eigen::Vector3d::Zero();          // on the obstacle surface
  };

  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  // Throws Error for a non-positive dimension.
  int add(const Obstacle& obstacle);
  const std::vector<Obstacle>& obstacles() const;

  // Signed distance from point p to the nearest obstacle surface. Obstacles whose bounding
  // box lies farther than `cutoff` are skipped without the exact query (a cheap cull for
  // costs that only care about distances below a margin).
  Distance point_distance(const Eigen::Vector3d& p,
                          double cutoff = std::numeric_limits<double>::infinity()) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isoemp
