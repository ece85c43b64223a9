#include "collision/collision_world.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace isoemp {
namespace {

CollisionWorld three_shapes() {
  CollisionWorld world;
  Obstacle sphere;
  sphere.type = Obstacle::Type::kSphere;
  sphere.radius = 0.2;
  sphere.pose.translation() << 1, 0, 0;
  world.add(sphere);
  Obstacle box;
  box.type = Obstacle::Type::kBox;
  box.size << 0.4, 0.2, 0.1;
  box.pose.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  box.pose.translation() << -1, 0, 0;
  world.add(box);
  Obstacle capsule;
  capsule.type = Obstacle::Type::kCapsule;
  capsule.radius = 0.05;
  capsule.length = 0.5;
  capsule.pose.translation() << 0, 2, 0;
  world.add(capsule);
  return world;
}

TEST(CollisionWorld, PointDistancesMatchAnalyticValues) {
  const CollisionWorld world = three_shapes();
  // Sphere: outside and inside.
  EXPECT_NEAR(world.point_distance({1.5, 0, 0}).distance, 0.3, 1e-6);
  EXPECT_NEAR(world.point_distance({1.1, 0, 0}).distance, -0.1, 1e-6);
  // Rotated box: above a face, inside, and off a vertical edge.
  EXPECT_NEAR(world.point_distance({-1, 0, 0.3}).distance, 0.25, 1e-6);
  EXPECT_NEAR(world.point_distance({-1, 0, 0.01}).distance, -0.04, 1e-6);
  const Eigen::Vector2d local = Eigen::Rotation2Dd(-0.5) * Eigen::Vector2d(-0.3, 0.0);
  const double edge = Eigen::Vector2d(std::abs(local.x()) - 0.2, std::abs(local.y()) - 0.1).norm();
  EXPECT_NEAR(world.point_distance({-1.3, 0, 0}).distance, edge, 1e-6);
  // Capsule: beside the cylinder, past a cap, inside.
  EXPECT_NEAR(world.point_distance({0.2, 2, 0.1}).distance, 0.15, 1e-6);
  EXPECT_NEAR(world.point_distance({0, 2, 0.5}).distance, 0.2, 1e-6);
  EXPECT_NEAR(world.point_distance({0, 2.01, 0.1}).distance, -0.04, 1e-6);
  const CollisionWorld::Distance d = world.point_distance({1.5, 0, 0});
  EXPECT_EQ(d.obstacle, 0);
  EXPECT_LT((d.closest - Eigen::Vector3d(1.2, 0, 0)).norm(), 1e-6);
}

TEST(CollisionWorld, CutoffSkipsFarObstacles) {
  const CollisionWorld world = three_shapes();
  const CollisionWorld::Distance d = world.point_distance({5, 5, 5}, 0.1);
  EXPECT_EQ(d.obstacle, -1);
  EXPECT_TRUE(std::isinf(d.distance));
  EXPECT_EQ(world.point_distance({1.25, 0, 0}, 0.1).obstacle, 0);
}

TEST(CollisionWorld, RejectsDegenerateShapes) {
  CollisionWorld world;
  Obstacle o;
  o.type = Obstacle::Type::kBox;
  o.name = "flat";
  o.size << 1, 0, 1;
  EXPECT_THROW(world.add(o), Error);
}

}  // namespace
}  // namespace isoemp
