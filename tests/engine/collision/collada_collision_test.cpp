// Collision with Collada meshes agrees with the same box as a primitive and as STL: the
// geometry rule (engine/geometry/mesh_file.h) is shared with the renderer.
#include <random>

#include <gtest/gtest.h>

#include "collision/collision_world.h"
#include "ik/random_configuration.h"
#include "kinematics/forward_kinematics.h"
#include "support/robot_gallery.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

struct Case {
  const char* name;
  const char* up_axis;
  double unit;
  Eigen::Vector3d node_offset;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class ColladaObstacle : public ::testing::TestWithParam<Case> {};

// Edges and centre exact in float, so that the mesh's vertices are the primitive's corners.
TEST_P(ColladaObstacle, SignedDistancesEqualThoseToTheSameBox) {
  const Case& c = GetParam();
  test::ColladaBox box;
  box.size = {0.25, 0.125, 0.5};
  box.centre = {0.375, -0.25, 0.5};
  box.up_axis = c.up_axis;
  box.unit = c.unit;
  box.node_offset = c.node_offset;
  const std::string dae = test::temp_path(std::string(c.name) + "_obstacle.dae");
  test::write_collada_box(dae, box);
  const std::string stl = test::temp_path(std::string(c.name) + "_obstacle.stl");
  test::write_stl_box(stl, box.size, box.centre);

  Obstacle primitive;
  primitive.type = Obstacle::Type::kBox;
  primitive.size = box.size;
  primitive.pose.translation() = box.centre;
  Obstacle mesh;
  mesh.type = Obstacle::Type::kMesh;
  mesh.mesh = dae;
  Obstacle stl_mesh = mesh;
  stl_mesh.mesh = stl;
  CollisionWorld with_box, with_dae, with_stl;
  with_box.add(primitive);
  with_dae.add(mesh);
  with_stl.add(stl_mesh);
  // Points around the box: in front of faces, off edges and corners, and inside.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  double worst_stl = 0, worst_face = 0, worst_edge = 0;
  int faces = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d p = box.centre + Eigen::Vector3d(u(rng), u(rng), u(rng));
    const double d_dae = with_dae.point_distance(p).distance;
    worst_stl = std::max(worst_stl, std::abs(d_dae - with_stl.point_distance(p).distance));
    // In front of a face the distance is exact; nearest an edge or corner the primitive's
    // edges are rounded by 0.1 um (collision_world.h), the mesh's are sharp.
    const Eigen::Vector3d outside = ((p - box.centre).cwiseAbs() - 0.5 * box.size).cwiseMax(0.0);
    const bool face = (outside.array() > 0.0).count() == 1;
    faces += face ? 1 : 0;
    double& worst = face ? worst_face : worst_edge;
    worst = std::max(worst, std::abs(d_dae - with_box.point_distance(p).distance));
  }
  EXPECT_LT(worst_stl, 1e-9) << "Collada against STL";
  EXPECT_GE(faces, 40);
  EXPECT_LT(worst_face, 1e-9) << "Collada against the primitive box, in front of a face";
  EXPECT_LT(worst_edge, 2e-7) << "Collada against the primitive box, off an edge or corner";
}

INSTANTIATE_TEST_SUITE_P(UpAxisUnitOffset, ColladaObstacle,
                         ::testing::Values(Case{"z_up", "Z_UP", 1.0, Eigen::Vector3d::Zero()},
                                           Case{"y_up", "Y_UP", 1.0, Eigen::Vector3d::Zero()},
                                           Case{"z_up_offset", "Z_UP", 1.0,
                                                Eigen::Vector3d(0.125, -0.5, 0.25)},
                                           Case{"z_up_mm", "Z_UP", 0.001, Eigen::Vector3d::Zero()}),
                         [](const auto& info) { return std::string(info.param.name); });

// Arm mode: each link's clearance with Collada collision meshes equals that with the same
// meshes as STL, at random configurations, around a sphere and a box.
TEST(ColladaArmCollision, LinkClearancesEqualThoseWithStlMeshes) {
  const test::Gallery g = test::write_gallery(test::temp_path("collision_gallery"));
  auto world = [](const std::string& urdf) {
    auto robot = std::make_shared<RobotModel>(RobotModel::from_urdf_file(urdf, "", "right_finger"));
    CollisionWorld w;
    Obstacle sphere;
    sphere.radius = 0.12;
    sphere.pose.translation() = Eigen::Vector3d(0.35, 0.1, 0.6);
    Obstacle box;
    box.type = Obstacle::Type::kBox;
    box.size = {0.3, 0.2, 0.4};
    box.pose.translation() = Eigen::Vector3d(-0.3, -0.35, 0.4);
    w.add(sphere);
    w.add(box);
    w.set_robot(robot);
    return std::make_pair(robot, std::move(w));
  };
  auto [robot, with_stl] = world(g.urdf);
  auto [robot_dae, with_dae] = world(g.urdf_collada_collision);
  std::mt19937_64 rng(2);
  KinematicsWorkspace ws(*robot);
  Eigen::VectorXd q(robot->dof());
  std::vector<CollisionWorld::LinkClearance> a, b;
  double worst = 0;
  int finite = 0;
  for (int i = 0; i < 40; ++i) {
    random_configuration(*robot, rng, q);
    forward_kinematics(*robot, q, ws);
    with_stl.link_clearances(ws, std::numeric_limits<double>::infinity(), a);
    with_dae.link_clearances(ws, std::numeric_limits<double>::infinity(), b);
    ASSERT_EQ(a.size(), b.size());
    for (size_t l = 0; l < a.size(); ++l) {
      if (!std::isfinite(a[l].distance)) continue;
      ++finite;
      worst = std::max(worst, std::abs(a[l].distance - b[l].distance));
      EXPECT_EQ(a[l].obstacle, b[l].obstacle);
    }
  }
  EXPECT_GT(finite, 100);
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace isoemp
