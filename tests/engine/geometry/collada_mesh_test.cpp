// Collada as RViz and MoveIt read it: the root rotation assimp adds for the up axis dropped,
// the unit and node offsets kept; the file's own material colours.
#include <fstream>

#include <gtest/gtest.h>

#include "common/error.h"
#include "geometry/mesh_file.h"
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

class ColladaBoxLands : public ::testing::TestWithParam<Case> {};

TEST_P(ColladaBoxLands, WhereTheUrdfPrimitiveBoxLands) {
  const Case& c = GetParam();
  test::ColladaBox box;
  box.size = {0.1, 0.2, 0.4};  // unequal edges: any turn of the axes shows
  box.centre = {0.3, -0.1, 0.25};
  box.up_axis = c.up_axis;
  box.unit = c.unit;
  box.node_offset = c.node_offset;
  const std::string path = test::temp_path(std::string(c.name) + ".dae");
  test::write_collada_box(path, box);
  const TriangleMesh mesh = load_mesh_file(path);
  TriangleMesh primitive;
  primitive.append(make_box(box.size), Eigen::Isometry3d(Eigen::Translation3d(box.centre)));
  EXPECT_TRUE(mesh.bounds().min().isApprox(primitive.bounds().min(), 1e-6))
      << mesh.bounds().min().transpose();
  EXPECT_TRUE(mesh.bounds().max().isApprox(primitive.bounds().max(), 1e-6))
      << mesh.bounds().max().transpose();
  // Flat faces with outward normals, as the primitive's: every normal is an axis, and
  // points away from the centre.
  ASSERT_EQ(mesh.positions.size(), mesh.normals.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    EXPECT_NEAR(mesh.normals[i].cwiseAbs().maxCoeff(), 1.0f, 1e-5);
    EXPECT_GT(mesh.normals[i].dot(mesh.positions[i] - box.centre.cast<float>()), 0.0f);
  }
  // Scaled by the URDF <mesh scale> after the file's own placement.
  const TriangleMesh scaled = load_mesh_file(path, {2, 1, 0.5});
  EXPECT_NEAR(scaled.bounds().max().x(), 2 * primitive.bounds().max().x(), 1e-6);
  EXPECT_NEAR(scaled.bounds().max().z(), 0.5 * primitive.bounds().max().z(), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(
    UpAxisUnitOffset, ColladaBoxLands,
    ::testing::Values(Case{"z_up", "Z_UP", 1.0, Eigen::Vector3d::Zero()},
                      Case{"y_up", "Y_UP", 1.0, Eigen::Vector3d::Zero()},
                      Case{"z_up_mm", "Z_UP", 0.001, Eigen::Vector3d::Zero()},
                      Case{"y_up_mm", "Y_UP", 0.001, Eigen::Vector3d::Zero()},
                      Case{"z_up_offset", "Z_UP", 1.0, Eigen::Vector3d(0.05, -0.2, 0.1)},
                      Case{"z_up_cm_offset", "Z_UP", 0.01, Eigen::Vector3d(0.05, -0.2, 0.1)}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ColladaMesh, TheRuleIsForColladaOnly) {
  EXPECT_TRUE(is_collada_file("a/b/link.dae"));
  EXPECT_TRUE(is_collada_file("LINK.DAE"));
  EXPECT_TRUE(is_collada_file("link.zae"));
  EXPECT_FALSE(is_collada_file("link.stl"));
  EXPECT_FALSE(is_collada_file("dae"));
  // An STL of the same box is where assimp puts it, the same place.
  const std::string stl = test::temp_path("same_box.stl");
  test::write_stl_box(stl, {0.1, 0.2, 0.4}, {0.3, -0.1, 0.25});
  const TriangleMesh m = load_mesh_file(stl);
  EXPECT_TRUE(m.bounds().min().isApprox(Eigen::Vector3f(0.25f, -0.2f, 0.05f), 1e-6));
}

TEST(ColladaMesh, CarriesItsOwnMaterialColourOnlyWhenItHasOne) {
  test::ColladaBox box;
  box.color = Eigen::Vector3d(0.2, 0.45, 0.8);
  const std::string coloured = test::temp_path("coloured.dae");
  test::write_collada_box(coloured, box);
  const TriangleMesh m = load_mesh_file(coloured);
  ASSERT_EQ(m.colors.size(), m.positions.size());
  for (const auto& c : m.colors) EXPECT_TRUE(c.isApprox(Eigen::Vector4f(0.2f, 0.45f, 0.8f, 1.f)));
  // No material in the file (assimp's stand-in does not count), nor in an STL.
  box.color.reset();
  const std::string plain = test::temp_path("plain.dae");
  test::write_collada_box(plain, box);
  EXPECT_TRUE(load_mesh_file(plain).colors.empty());
  const std::string stl = test::temp_path("plain.stl");
  test::write_stl_box(stl, box.size, box.centre);
  EXPECT_TRUE(load_mesh_file(stl).colors.empty());
  // Appending keeps colours per vertex: the uncoloured part gets the neutral grey.
  TriangleMesh both = load_mesh_file(plain);
  both.append(m);
  ASSERT_EQ(both.colors.size(), both.positions.size());
  EXPECT_TRUE(both.colors.front().isApprox(TriangleMesh::kNeutralGrey));
  EXPECT_TRUE(both.colors.back().isApprox(m.colors.back()));
}

TEST(ColladaMesh, UnreadableFileIsOneErrorNamingIt) {
  const std::string bad = test::write_temp_file("broken.dae", "<COLLADA><library_geometries>");
  try {
    load_mesh_file(bad);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(bad), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace isoemp
