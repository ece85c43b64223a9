#include "geometry/triangle_mesh.h"

#include <fstream>

#include <gtest/gtest.h>

#include "common/error.h"
#include "geometry/mesh_file.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

// Signed volume by the divergence theorem: positive for closed outward-wound meshes.
double volume(const TriangleMesh& m) {
  double v = 0;
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    const Eigen::Vector3d a = m.positions[m.indices[i]].cast<double>();
    const Eigen::Vector3d b = m.positions[m.indices[i + 1]].cast<double>();
    const Eigen::Vector3d c = m.positions[m.indices[i + 2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

TEST(TriangleMesh, PrimitivesHaveTheirVolumeAndOutwardWinding) {
  EXPECT_NEAR(volume(make_box({0.2, 0.3, 0.4})), 0.024, 1e-6);
  EXPECT_NEAR(volume(make_sphere(0.5, 64, 48)), 4.0 / 3.0 * M_PI * 0.125, 0.01);
  EXPECT_NEAR(volume(make_cylinder(0.1, 0.5, 64)), M_PI * 0.01 * 0.5, 1e-3);
  EXPECT_NEAR(volume(make_capsule(0.1, 0.5, 64, 16)), M_PI * 0.01 * 0.5 + 4.0 / 3.0 * M_PI * 0.001,
              1e-3);
  EXPECT_NEAR(volume(make_cone(0.1, 0.3, 64)), M_PI * 0.01 * 0.3 / 3.0, 1e-3);
  const TriangleMesh cylinder = make_cylinder(0.1, 0.5);
  EXPECT_NEAR(cylinder.bounds().max().z(), 0.25f, 1e-6);
  for (const auto& n : cylinder.normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-5);
}

TEST(MeshFile, ReadsObjAndStlAndScales) {
  const std::string obj = test::temp_path("tetra.obj");
  std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const TriangleMesh m = load_mesh_file(obj, {2, 2, 2});
  EXPECT_EQ(m.indices.size(), 12u);
  EXPECT_NEAR(m.bounds().max().x(), 2.0f, 1e-6);
  EXPECT_NEAR(volume(m), 8.0 / 6.0, 1e-6);
  const std::string stl = test::temp_path("tri.stl");
  std::ofstream(stl)
      << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
         "endloop\nendfacet\nendsolid t\n";
  EXPECT_EQ(load_mesh_file(stl).indices.size(), 3u);
  EXPECT_THROW(load_mesh_file(test::temp_path("missing.obj")), Error);
}

}  // namespace
}  // namespace isoemp
