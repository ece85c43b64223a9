#include "cost/cost_model.h"

#include <gtest/gtest.h>

#include "support/test_paths.h"

namespace isoemp {
namespace {

TEST(CostModel, EachTermFollowsItsEquation) {
  auto model =
      std::make_shared<RobotModel>(RobotModel::from_urdf_file(test::asset("robots/planar3r.urdf")));
  auto world = std::make_shared<CollisionWorld>();
  Obstacle sphere;
  sphere.radius = 0.1;
  sphere.pose.translation() << 0.5, 0.0, 0.0;
  world->add(sphere);
  ViaPoint via;
  via.time = 0.1;  // step 1 at dt = 0.1
  via.position << 0.5, 0.2, 0.0;
  via.speed = 1.0;
  CostWeights weights;
  weights.w = 2;
  weights.v1 = 3;
  weights.v2 = 5;
  weights.v3 = 7;
  weights.joint_acceleration = 0.5;
  CollisionSettings collision;
  collision.margin = 0.05;
  const CostModel cost(weights, world, collision, {via}, 0.1, model);

  const int T = 3;
  Eigen::MatrixXd X_H = Eigen::MatrixXd::Zero(T, 3);
  Eigen::MatrixXd X_D = Eigen::MatrixXd::Zero(T, 3);
  X_D(1, 0) = 0.3;  // one sample 0.3 m off the demonstration
  Eigen::MatrixXd X_W(T, 3);
  X_W << 0.5, 0.12, 0.0,  // 0.02 from the sphere: 0.03 inside the margin
      0.5, 0.25, 0.0,     // clear; 0.05 from the via-point
      0.5, 0.0, 0.0;      // at the centre: 0.1 deep, 0.15 inside the margin
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(T, 3);
  q(1, 0) = 0.01;  // acceleration at step 1: (0 - 0.02 + 0) / dt^2 = -2 rad/s^2
  Eigen::VectorXd e(T);
  e << 0.1, 0.2, 0.3;

  const CostBreakdown c = cost.evaluate({X_H, X_D, X_W, q, e});
  EXPECT_NEAR(c.ik, 2 * 0.6, 1e-12);
  EXPECT_NEAR(c.dissimilarity, 3 * 0.3, 1e-12);
  EXPECT_NEAR(c.collision, 5 * (0.03 + 0.15), 1e-6);
  // Speed at step 1: horizontal (X_2 - X_0) / (2 dt) = (0, -0.12) / 0.2 -> 0.6 m/s.
  EXPECT_NEAR(cost.horizontal_speed(X_W, 1), 0.6, 1e-12);
  EXPECT_NEAR(c.via_point, 7 * (0.05 + std::abs(0.6 - 1.0)), 1e-12);
  EXPECT_NEAR(c.joint_acceleration, 0.5 * (2.0 * 2.0) * 0.1, 1e-9);
  EXPECT_NEAR(c.total, c.ik + c.dissimilarity + c.collision + c.via_point + c.joint_acceleration,
              1e-12);
}

TEST(CostModel, LimitsTermChargesTheOverLimitFractionsOfVelocityAndAcceleration) {
  auto model =
      std::make_shared<RobotModel>(RobotModel::from_urdf_file(test::asset("robots/planar3r.urdf")));
  CostWeights weights;
  weights.w = weights.v1 = weights.v2 = weights.v3 = 0.0;
  weights.v4 = 10.0;
  CostModel cost(weights, std::make_shared<CollisionWorld>(), {}, {}, 0.1, model);
  JointLimits limits;
  limits.velocity = Eigen::Vector3d(1.0, 1.0, 1.0);
  limits.acceleration = Eigen::Vector3d(100.0, 100.0, 100.0);
  limits.effort = Eigen::Vector3d(1.0, 1.0, 1.0);
  cost.set_joint_limits(limits);
  const int T = 5;
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(T, 3);
  for (int t = 0; t < T; ++t) q(t, 0) = 0.2 * t;  // 2 rad/s everywhere: 1 over at each of 5 steps
  q(2, 2) = 0.5;  // joint 3: a bump of 5 rad/s at steps 1 and 3; qdd -100 at 2, +50 at 1 and 3
  const Eigen::MatrixXd X = Eigen::MatrixXd::Zero(T, 3);
  const Eigen::VectorXd e = Eigen::VectorXd::Zero(T);
  const CostBreakdown c = cost.evaluate({X, X, X, q, e});
  // Velocity over-limit: joint 1 5 x (2/1 - 1) = 5; joint 3 at steps 1 and 3: |0.5/0.2| = 2.5 ->
  // 1.5 each = 3. Acceleration: joint 3 at step 2 |-100| / 100 - 1 = 0 (at the limit), others
  // below: 0.
  EXPECT_NEAR(c.limits, 10.0 * (5.0 + 3.0), 1e-9);
  EXPECT_NEAR(c.total, c.limits, 1e-12);
  // Over the acceleration limit too.
  limits.acceleration = Eigen::Vector3d(25.0, 25.0, 25.0);
  cost.set_joint_limits(limits);
  // joint 3: qdd = 50 at 1 and 3 (1 over each), -100 at 2 (3 over), ends copy: 50 at 0 and 4.
  EXPECT_NEAR(cost.evaluate({X, X, X, q, e}).limits, 10.0 * (8.0 + 1 + 1 + 3 + 1 + 1), 1e-9);
  // Charged from 0.97 of each limit: joint 2 at 0.98 rad/s (below the limit of 1) pays
  // 0.98 / 0.97 - 1 at each of the 5 steps.
  limits.acceleration = Eigen::Vector3d(100.0, 100.0, 100.0);
  Eigen::MatrixXd near = Eigen::MatrixXd::Zero(T, 3);
  for (int t = 0; t < T; ++t) near(t, 1) = 0.098 * t;
  cost.set_joint_limits(limits);
  EXPECT_EQ(cost.evaluate({X, X, X, near, e}).limits, 0.0);
  cost.set_joint_limits(limits, 0.97);
  EXPECT_NEAR(cost.evaluate({X, X, X, near, e}).limits, 10.0 * 5 * (0.98 / 0.97 - 1.0), 1e-9);
  // No limits set: no term.
  cost.set_joint_limits({});
  EXPECT_EQ(cost.evaluate({X, X, X, q, e}).limits, 0.0);
}

}  // namespace
}  // namespace isoemp
