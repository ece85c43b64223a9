// Whole-arm collision: link shapes against obstacles, planes, meshes and each other.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "collision/collision_world.h"
#include "kinematics/forward_kinematics.h"
#include "optim/isoemp_optimizer.h"
#include "scene/problem_builder.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

// One link "probe" on a prismatic x joint, carrying `collision` at its origin.
std::shared_ptr<RobotModel> probe(const std::string& collision) {
  const std::string urdf = R"(<robot name="probe"><link name="base"/>
    <link name="probe"><collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry>)" +
                           collision + R"(</geometry></collision></link>
    <joint name="slide" type="prismatic"><parent link="base"/><child link="probe"/><axis xyz="1 0 0"/>
      <limit lower="-5" upper="5" velocity="1" effort="1"/></joint></robot>)";
  return std::make_shared<RobotModel>(RobotModel::from_urdf_string(urdf, "probe.urdf"));
}

double clearance_at(const CollisionWorld& world, const RobotModel& robot, double x) {
  KinematicsWorkspace ws(robot);
  forward_kinematics(robot, Eigen::VectorXd::Constant(1, x), ws);
  std::vector<CollisionWorld::LinkClearance> out;
  world.link_clearances(ws, std::numeric_limits<double>::infinity(), out);
  return out.back().distance;  // the probe link
}

Obstacle sphere_at(const Eigen::Vector3d& c, double r) {
  Obstacle o;
  o.type = Obstacle::Type::kSphere;
  o.radius = r;
  o.pose.translation() = c;
  return o;
}

TEST(ArmCollision, KnownShapePairsMatchAnalyticDistances) {
  {  // sphere link vs sphere obstacle
    CollisionWorld world;
    world.add(sphere_at({1, 0, 0}, 0.2));
    const auto robot = probe(R"(<sphere radius="0.1"/>)");
    world.set_robot(robot);
    EXPECT_NEAR(clearance_at(world, *robot, 0.0), 0.7, 1e-6);
    EXPECT_NEAR(clearance_at(world, *robot, 0.75), -0.05, 1e-6);  // penetration
    EXPECT_NEAR(clearance_at(world, *robot, 1.0), -0.3, 1e-6);    // concentric
  }
  {  // box link vs sphere obstacle: face and corner
    CollisionWorld world;
    world.add(sphere_at({1, 0, 0}, 0.1));
    const auto robot = probe(R"(<box size="0.2 0.4 0.6"/>)");
    world.set_robot(robot);
    EXPECT_NEAR(clearance_at(world, *robot, 0.0), 1.0 - 0.1 - 0.1, 1e-6);
    EXPECT_NEAR(clearance_at(world, *robot, 0.85), -0.05, 1e-6);
    CollisionWorld corner;
    corner.add(sphere_at({1, 1, 1}, 0.1));
    corner.set_robot(robot);
    EXPECT_NEAR(clearance_at(corner, *robot, 0.0), Eigen::Vector3d(0.9, 0.8, 0.7).norm() - 0.1,
                1e-6);
  }
  {  // capsule link (a cylinder asked as capsule) vs box obstacle
    CollisionWorld world;
    Obstacle box;
    box.type = Obstacle::Type::kBox;
    box.size << 0.2, 0.2, 0.2;
    box.pose.translation() << 1, 0, 0;
    world.add(box);
    const auto robot = probe(R"(<cylinder radius="0.05" length="0.4"/>)");
    world.set_robot(robot, /*capsules=*/true);
    EXPECT_NEAR(clearance_at(world, *robot, 0.0), 0.9 - 0.05, 1e-6);
    EXPECT_NEAR(clearance_at(world, *robot, 0.88), -0.03, 1e-6);
    world.set_robot(robot, /*capsules=*/false);  // the plain cylinder: same along x
    EXPECT_NEAR(clearance_at(world, *robot, 0.0), 0.9 - 0.05, 1e-6);
  }
}

TEST(ArmCollision, TablePlaneAndMeshObstacles) {
  CollisionWorld world;
  Obstacle table;
  table.type = Obstacle::Type::kPlane;
  table.normal = Eigen::Vector3d::UnitZ();
  table.offset = -0.3;  // solid below z = -0.3
  world.add(table);
  const auto robot = probe(R"(<box size="0.2 0.2 0.2"/>)");
  world.set_robot(robot);
  EXPECT_NEAR(clearance_at(world, *robot, 0.0), 0.2, 1e-6);
  EXPECT_NEAR(world.point_distance({0, 0, -0.5}).distance, -0.2, 1e-12);

  // A unit cube as an OBJ, scaled to 0.4 m, 1 m along x: collides as its hull.
  const std::string obj = test::temp_path("cube.obj");
  std::ofstream(obj) << "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
                        "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
                        "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
                        "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  CollisionWorld meshes;
  Obstacle mesh;
  mesh.type = Obstacle::Type::kMesh;
  mesh.mesh = obj;
  mesh.scale = Eigen::Vector3d::Constant(0.4);
  mesh.pose.translation() << 1, 0, 0;
  meshes.add(mesh);
  meshes.set_robot(robot);
  EXPECT_NEAR(clearance_at(meshes, *robot, 0.0), 1.0 - 0.2 - 0.1, 1e-6);
  EXPECT_LT(clearance_at(meshes, *robot, 0.8), 0.0);  // it collides
  EXPECT_NEAR(meshes.point_distance({1, 0, 0.5}).distance, 0.3, 1e-6);
}

TEST(ArmCollision, SelfCollisionOfNonAdjacentLinksIsOptional) {
  // Three bars of 0.5, 0.03 and 0.5 m: at q = (0, pi/2, pi/2) the third lies back along the
  // first, 3 cm away, and their 4 cm thick boxes overlap.
  auto bar = [](const std::string& name, double length) {
    return "<link name=\"" + name + "\"><collision><origin xyz=\"" + std::to_string(length / 2) +
           " 0 0\"/><geometry><box size=\"" + std::to_string(length) +
           " 0.04 0.04\"/></geometry></collision></link>";
  };
  auto joint = [](const std::string& name, const std::string& parent, const std::string& child,
                  double x) {
    return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/><origin xyz=\"" + std::to_string(x) +
           " 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" velocity=\"1\" "
           "effort=\"1\"/></joint>";
  };
  const std::string urdf = "<robot name=\"folding\"><link name=\"base\"/>" + bar("a", 0.5) +
                           bar("b", 0.03) + bar("c", 0.5) + joint("j1", "base", "a", 0) +
                           joint("j2", "a", "b", 0.5) + joint("j3", "b", "c", 0.03) + "</robot>";
  const auto robot =
      std::make_shared<RobotModel>(RobotModel::from_urdf_string(urdf, "folding.urdf"));
  KinematicsWorkspace ws(*robot);
  forward_kinematics(*robot, Eigen::Vector3d(0.0, M_PI / 2, M_PI / 2), ws);
  std::vector<CollisionWorld::LinkClearance> out;
  CollisionWorld world;
  world.set_robot(robot);
  world.link_clearances(ws, 1.0, out);
  for (const auto& c : out) EXPECT_TRUE(std::isinf(c.distance));  // off, and no obstacles
  world.set_robot(robot, false, /*self_collision=*/true);
  world.link_clearances(ws, 1.0, out);
  ASSERT_EQ(out.size(), 4u);                  // base, a, b, c
  EXPECT_NEAR(out[1].distance, -0.01, 1e-6);  // a and c overlap by 1 cm
  EXPECT_EQ(out[1].other_link, 3);
  EXPECT_TRUE(std::isinf(out[2].distance));                        // b is adjacent to both
  forward_kinematics(*robot, Eigen::Vector3d(0.0, 0.3, 0.3), ws);  // opened up: clear
  world.link_clearances(ws, 1.0, out);
  for (const auto& c : out) EXPECT_FALSE(c.distance < 0.0);
}

// The letter on the planar arm with a box at the elbow: the end-effector path is clear, the
// arm is not. Arm mode sees it and the search moves the elbow out.
TEST(ArmCollision, ElbowHitSeenInArmModeAndAvoidedByTheSearch) {
  Scene scene = load_scene(test::asset("scenes/letter_a_planar3r.json"));
  Obstacle box;
  box.type = Obstacle::Type::kBox;
  box.name = "fixture";
  box.size << 0.12, 0.08, 0.2;
  box.pose.translation() << 0.5, -0.12, 0.0;
  scene.obstacles = {box};
  scene.optimizer.updates = 60;

  scene.collision.mode = Scene::Collision::Mode::kArm;
  const auto arm_problem = build_problem(scene);
  IsoempOptimizer optimizer(arm_problem);
  ASSERT_TRUE(optimizer.step());
  const double initial_arm_collision = optimizer.history().front()->cost.collision;
  EXPECT_GT(initial_arm_collision, 0.0);

  scene.collision.mode = Scene::Collision::Mode::kPath;
  Scene path_scene = scene;
  path_scene.optimizer.updates = 0;
  const auto path_only = IsoempOptimizer(build_problem(path_scene)).run();
  EXPECT_EQ(path_only->cost.collision, 0.0);  // the path alone never comes near the box

  const auto last = optimizer.run();
  EXPECT_EQ(last->cost.collision, 0.0) << "initial " << initial_arm_collision;
}

}  // namespace
}  // namespace isoemp
