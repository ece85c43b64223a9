// Whole-arm collision: link shapes against obstacles, planes, meshes and each other.
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "collision/closed_form_distance.h"
#include "collision/collision_world.h"
#include "kinematics/forward_kinematics.h"
#include "optim/isoemp_optimizer.h"
#include "scene/problem_builder.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

// One link "probe" on a prismatic x joint, carrying `collision` at its origin (turned by rpy).
std::shared_ptr<RobotModel> probe(const std::string& collision, const std::string& rpy = "0 0 0") {
  const std::string urdf = R"(<robot name="probe"><link name="base"/>
    <link name="probe"><collision><origin xyz="0 0 0" rpy=")" +
                           rpy + R"("/><geometry>)" + collision + R"(</geometry></collision></link>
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

// A unit cube centred on the origin as an OBJ file in the test folder; returns its path.
std::string unit_cube_obj(const std::string& name) {
  const std::string obj = test::temp_path(name);
  std::ofstream(obj) << "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
                        "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
                        "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
                        "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  return obj;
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
  const std::string obj = unit_cube_obj("cube.obj");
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

// Spheres and capsules against boxes have closed forms; a box given as a mesh goes through
// Bullet's GJK/EPA. Both must agree, apart and penetrating, at any orientation.
TEST(ArmCollision, ClosedFormsAgreeWithGjkAndEpa) {
  const std::string obj = unit_cube_obj("unit_cube.obj");
  Obstacle box;
  box.type = Obstacle::Type::kBox;
  box.size << 0.3, 0.2, 0.4;
  box.pose.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  box.pose.translation() << 0.5, 0.05, 0.02;
  Obstacle mesh = box;
  mesh.type = Obstacle::Type::kMesh;
  mesh.mesh = obj;
  mesh.scale = box.size;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), x(-0.2, 1.2);
  int penetrating = 0;
  for (const std::string shape :
       {R"(<cylinder radius="0.05" length="0.3"/>)", R"(<sphere radius="0.08"/>)"}) {
    for (int trial = 0; trial < 40; ++trial) {
      const std::string rpy = std::to_string(angle(rng)) + " " + std::to_string(angle(rng)) + " " +
                              std::to_string(angle(rng));
      const auto robot = probe(shape, rpy);
      CollisionWorld closed, bullet;
      closed.add(box);
      bullet.add(mesh);
      closed.set_robot(robot, /*capsules=*/true);
      bullet.set_robot(robot, /*capsules=*/true);
      const double at = x(rng);
      const double d = clearance_at(closed, *robot, at);
      EXPECT_NEAR(d, clearance_at(bullet, *robot, at), 1e-6) << shape << " rpy " << rpy;
      penetrating += d < 0.0;
    }
  }
  EXPECT_GT(penetrating, 10);
}

// The golf arm scene's pairs one by one, nothing culled: each link's capsules and spheres
// against the table plane, the fixture box and the head sphere.
double unculled_clearance(const Scene& scene, const KinematicsWorkspace& ws,
                          const ChainLink& link) {
  double best = std::numeric_limits<double>::infinity();
  for (const LinkShape& s : link.collisions) {
    const Eigen::Isometry3d pose = link_pose(ws, link) * s.origin;
    const double half = s.type == LinkShape::Type::kCylinder ? 0.5 * s.length : 0.0;
    const Eigen::Vector3d a = pose * Eigen::Vector3d(0, 0, -half);
    const Eigen::Vector3d b = pose * Eigen::Vector3d(0, 0, half);
    for (const Obstacle& o : scene.obstacles) {
      double d = 0.0;
      if (o.type == Obstacle::Type::kPlane) {
        d = std::min(o.normal.dot(a), o.normal.dot(b)) - o.offset;
      } else if (o.type == Obstacle::Type::kSphere) {
        d = point_segment_distance(o.pose.translation(), a, b) - o.radius;
      } else {
        const Eigen::Vector3d la = o.pose.inverse() * a, lb = o.pose.inverse() * b;
        d = segment_box_distance(la, lb, 0.5 * o.size);
        if (d == 0.0) d = -segment_box_depth(la, lb, 0.5 * o.size);
      }
      best = std::min(best, d - s.radius);
    }
  }
  return best;
}

// The bounding-sphere and bounding-box culls may only drop what lies beyond the cutoff: every
// clearance below it is the one an uncut query finds, and the nearest pair is never lost.
TEST(ArmCollision, CullingKeepsEveryClearanceBelowTheCutoff) {
  const Scene scene = load_scene(test::asset("scenes/golf_lwr4_arm.json"));
  const auto problem = build_problem(scene);
  const CollisionWorld& world = problem->cost.world();
  const RobotModel& robot = *problem->model;
  const double cutoff = problem->cost.collision().margin;
  std::mt19937 rng(3);
  KinematicsWorkspace ws(robot);
  std::vector<CollisionWorld::LinkClearance> culled, all;
  int below = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
      q[i] = std::uniform_real_distribution<double>(robot.joints()[i].lower,
                                                    robot.joints()[i].upper)(rng);
    }
    forward_kinematics(robot, q, ws);
    world.link_clearances(ws, cutoff, culled);
    world.link_clearances(ws, std::numeric_limits<double>::infinity(), all);
    ASSERT_EQ(culled.size(), all.size());
    for (size_t l = 0; l < all.size(); ++l) {
      if (robot.links()[l].joint >= 0) {
        // A link's first penetration found ends its search, so only the sign is compared then.
        const double oracle = unculled_clearance(scene, ws, robot.links()[l]);
        if (oracle > 0.0) {
          // 1e-6: the world's boxes have edges rounded by 0.1 um, as Bullet's.
          EXPECT_NEAR(all[l].distance, oracle, 1e-6) << "link " << l;
        }
        EXPECT_EQ(all[l].distance < 0.0, oracle < 0.0) << "link " << l;
      }
      if (all[l].distance < cutoff) {
        ++below;
        EXPECT_EQ(culled[l].distance, all[l].distance) << "link " << l;
        EXPECT_EQ(culled[l].obstacle, all[l].obstacle) << "link " << l;
      } else {
        EXPECT_FALSE(culled[l].distance < cutoff) << "link " << l;
      }
    }
  }
  EXPECT_GT(below, 50);
}

// The arm scene's obstacles (a plane, a box, a sphere at the arm's full reach) and one of each
// other kind within its reach, for the path culls.
void add_path_cull_obstacles(const Scene& scene, CollisionWorld& world) {
  for (const Obstacle& o : scene.obstacles) world.add(o);  // a plane, a box and a sphere
  Obstacle capsule;
  capsule.type = Obstacle::Type::kCapsule;
  capsule.radius = 0.06;
  capsule.length = 0.5;
  capsule.pose.linear() = Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitX()).matrix();
  capsule.pose.translation() << 0.0, -0.65, 0.3;
  world.add(capsule);
  world.add(sphere_at({0.5, -0.3, 0.6}, 0.1));  // the scene's head is at the arm's full reach
  const std::string obj = unit_cube_obj("path_cull_cube.obj");
  Obstacle mesh;
  mesh.type = Obstacle::Type::kMesh;
  mesh.mesh = obj;
  mesh.scale << 0.2, 0.2, 0.2;
  mesh.pose.translation() << -0.6, 0.45, 0.45;
  world.add(mesh);
}

// Along a path the cull skips links that cannot yet have come near an obstacle: every step's
// answer must be the one the step gets alone, for each kind of obstacle, while the arm moves
// slowly and in jumps, in and out of the cutoff.
TEST(ArmCollision, PathCullAnswersEveryStepAsTheStepAlone) {
  const Scene scene = load_scene(test::asset("scenes/golf_lwr4_arm.json"));
  const auto problem = build_problem(scene);
  const RobotModel& robot = *problem->model;
  CollisionWorld world;
  add_path_cull_obstacles(scene, world);
  world.set_robot(problem->model, /*capsules=*/true);

  std::mt19937 rng(11);
  auto random_q = [&] {
    Eigen::VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
      q[i] = std::uniform_real_distribution<double>(robot.joints()[i].lower,
                                                    robot.joints()[i].upper)(rng);
    }
    return q;
  };
  KinematicsWorkspace ws(robot);
  std::vector<CollisionWorld::LinkClearance> along_path, alone;
  CollisionWorld::PathCull cull;
  int near = 0, clear = 0;
  std::vector<int> near_obstacle(world.obstacles().size());
  for (const double cutoff : {0.02, 0.15}) {
    for (int path = 0; path < 6; ++path) {
      // Straight through four random configurations, slowly or fast, with a jump between.
      cull.start();
      const double step = path % 2 == 0 ? 0.004 : 0.04;  // rad per step, the fastest joint
      Eigen::VectorXd q = random_q();
      for (int leg = 0; leg < 4; ++leg) {
        const Eigen::VectorXd from = leg == 2 ? random_q() : q, to = random_q();
        const int steps = static_cast<int>((to - from).cwiseAbs().maxCoeff() / step) + 1;
        for (int t = 1; t <= steps; ++t) {
          q = from + (to - from) * (static_cast<double>(t) / steps);
          forward_kinematics(robot, q, ws);
          world.link_clearances(ws.joint_frames.data(), cutoff, along_path, cull);
          world.link_clearances(ws, cutoff, alone);
          ASSERT_EQ(along_path.size(), alone.size());
          for (size_t l = 0; l < alone.size(); ++l) {
            ASSERT_EQ(along_path[l].distance, alone[l].distance)
                << "path " << path << " link " << l;
            ASSERT_EQ(along_path[l].obstacle, alone[l].obstacle)
                << "path " << path << " link " << l;
            ASSERT_EQ(along_path[l].other_link, alone[l].other_link);
            if (robot.links()[l].joint < 0) continue;
            if (alone[l].distance < cutoff) {
              ++near;
              ++near_obstacle[alone[l].obstacle];
            } else {
              ++clear;
            }
          }
        }
      }
    }
  }
  // The paths must pass near every obstacle, and stay clear of them mostly.
  for (size_t i = 0; i < near_obstacle.size(); ++i) {
    if (world.obstacles()[i].name != "operator's head") {
      EXPECT_GT(near_obstacle[i], 100) << world.obstacles()[i].name;
    }
  }
  EXPECT_GT(clear, 5 * near);
}

// The same for a point (path mode's end effector): along straight paths, slow and fast.
TEST(ArmCollision, PathCullAnswersEveryPointAsThePointAlone) {
  const Scene scene = load_scene(test::asset("scenes/golf_lwr4_arm.json"));
  CollisionWorld world;
  add_path_cull_obstacles(scene, world);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coordinate(-0.9, 0.9);
  auto random_point = [&] {  // one draw after the other: argument order is the compiler's
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) p[k] = coordinate(rng);
    return Eigen::Vector3d(p + Eigen::Vector3d(0.0, 0.0, 0.6));
  };
  CollisionWorld::PathCull cull;
  int near = 0, clear = 0;
  for (const double cutoff : {0.02, 0.15}) {
    for (int path = 0; path < 20; ++path) {
      cull.start();
      const double step = path % 2 == 0 ? 0.002 : 0.02;  // metres
      Eigen::Vector3d p = random_point();
      for (int leg = 0; leg < 4; ++leg) {
        const Eigen::Vector3d from = p, to = random_point();
        const int steps = static_cast<int>((to - from).norm() / step) + 1;
        for (int t = 1; t <= steps; ++t) {
          p = from + (to - from) * (static_cast<double>(t) / steps);
          const CollisionWorld::Distance along_path = world.point_distance(p, cutoff, cull);
          const CollisionWorld::Distance alone = world.point_distance(p, cutoff);
          ASSERT_EQ(along_path.distance, alone.distance) << "path " << path;
          ASSERT_EQ(along_path.obstacle, alone.obstacle) << "path " << path;
          ++(alone.distance < cutoff ? near : clear);
        }
      }
    }
  }
  EXPECT_GT(near, 1000);  // 9127 and 45426 (the same draws from any compiler)
  EXPECT_GT(clear, 3 * near);
}

// A link whose sphere no turn of the joints can bring within the cutoff of any obstacle is
// not checked at all; one that some turn can must be, wherever its centre is now: here an arm
// swinging about z, its sphere off the axis, and an obstacle on the far side of the circle.
TEST(ArmCollision, OnlyLinksTheJointsCanBringNearAreChecked) {
  const std::string urdf = R"(<robot name="swing"><link name="base"/>
    <link name="arm"><collision><origin xyz="0.5 0 0"/><geometry><sphere radius="0.05"/>
      </geometry></collision></link>
    <link name="hand"><collision><origin xyz="0.2 0 0" rpy="0 1.5708 0"/><geometry>
      <cylinder radius="0.03" length="0.2"/></geometry></collision></link>
    <joint name="turn" type="revolute"><parent link="base"/><child link="arm"/>
      <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-4" upper="4" velocity="1" effort="1"/></joint>
    <joint name="wrist" type="revolute"><parent link="arm"/><child link="hand"/>
      <origin xyz="0.5 0 0"/><axis xyz="0 1 0"/><limit lower="-4" upper="4" velocity="1" effort="1"/></joint>
    </robot>)";
  const auto robot = std::make_shared<RobotModel>(RobotModel::from_urdf_string(urdf, "swing.urdf"));
  const double cutoff = 0.05;
  KinematicsWorkspace ws(*robot);
  std::vector<CollisionWorld::LinkClearance> culled, exact;
  auto at = [&](const CollisionWorld& world, double turn, double wrist) {
    forward_kinematics(*robot, Eigen::Vector2d(turn, wrist), ws);
    world.link_clearances(ws, cutoff, culled);
    world.link_clearances(ws, std::numeric_limits<double>::infinity(), exact);
  };
  // Far below: the hand reaches 0.83 m from the shoulder, 1.03 m above the plane at most.
  Obstacle floor;
  floor.type = Obstacle::Type::kPlane;
  floor.offset = -1.0;
  CollisionWorld far;
  far.add(floor);
  far.set_robot(robot, /*capsules=*/true);
  at(far, 0.3, 1.4);
  for (size_t l = 1; l < culled.size(); ++l) {
    EXPECT_EQ(culled[l].distance, std::numeric_limits<double>::infinity()) << "link " << l;
    EXPECT_GT(exact[l].distance, cutoff) << "link " << l;
  }
  // Where the arm's sphere sits at turn = pi; at turn = 0 it is a metre away.
  CollisionWorld near;
  near.add(sphere_at({-0.5, 0, 0.3}, 0.1));
  near.set_robot(robot, /*capsules=*/true);
  int reached = 0;
  for (int k = 0; k <= 64; ++k) {
    const double turn = M_PI * k / 64.0;
    at(near, turn, -1.0);
    for (size_t l = 1; l < culled.size(); ++l) {
      if (exact[l].distance < cutoff) {
        ++reached;
        EXPECT_EQ(culled[l].distance, exact[l].distance) << "link " << l << " turn " << turn;
      }
    }
  }
  EXPECT_GT(reached, 5);
  EXPECT_LT(exact[1].distance, 0.0);  // at turn = pi, inside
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
  scene.weights.v4 = 0.0;  // the collision term alone: the joint limits would pull elsewhere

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

  optimizer.run();
  // What the search delivers (its best clean roll-out): the last update's may still touch.
  EXPECT_EQ(optimizer.result()->cost.collision, 0.0) << "initial " << initial_arm_collision;
}

}  // namespace
}  // namespace isoemp
