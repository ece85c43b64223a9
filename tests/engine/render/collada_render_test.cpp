// Collada visuals drawn as RViz draws them, and the colour rule: URDF material, else the
// mesh's own colour, else a neutral light grey.
#include <gtest/gtest.h>

#include "render/gl_context.h"
#include "render/renderer.h"
#include "support/golden_image.h"
#include "support/offscreen_render_suite.h"
#include "support/robot_gallery.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

constexpr int kWidth = 480;
constexpr int kHeight = 360;

class ColladaRender : public test::OffscreenRenderSuite<kWidth, kHeight> {};

OrbitCamera gallery_camera() {
  OrbitCamera c;
  c.azimuth = -60 * M_PI / 180;
  c.elevation = 20 * M_PI / 180;
  c.distance = 1.7;
  c.target = Eigen::Vector3d(0.2, 0, 0.45);
  return c;
}

RenderFrame gallery_frame(const std::string& urdf) {
  RenderFrame frame;
  frame.robot = std::make_shared<RobotModel>(RobotModel::from_urdf_file(urdf, "", "right_finger"));
  Eigen::VectorXd q(5);
  q << -0.5, 0.45, 1.1, 0.8, 0.03;
  frame.poses.push_back({q, 1.0f, {}});
  return frame;
}

// The vendor's Collada visuals (Z_UP, Y_UP, millimetres, centimetres with a node offset,
// named and inline materials, a mesh colour, an uncoloured part), the same boxes as STL and
// as URDF primitives: one picture.
TEST_F(ColladaRender, GalleryArmColladaStlAndPrimitivesDrawTheSamePicture) {
  const test::Gallery g = test::write_gallery(test::temp_path("render_gallery"));
  test::expect_matches_golden(render(gallery_frame(g.urdf), gallery_camera()), "gallery_arm");
  test::expect_matches_golden(render(gallery_frame(g.urdf_stl_visuals), gallery_camera()),
                              "gallery_arm");
  test::expect_matches_golden(render(gallery_frame(g.urdf_primitives), gallery_camera()),
                              "gallery_arm");
}

// The centre pixel of a box filling the middle of the picture.
Eigen::Vector3i centre_pixel(const Image& image) {
  const size_t i = 4 * (static_cast<size_t>(kHeight / 2) * kWidth + kWidth / 2);
  return Eigen::Vector3i(image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]);
}

TEST_F(ColladaRender, UrdfMaterialWinsThenMeshColourThenNeutralGrey) {
  test::ColladaBox box;
  box.size = {0.3, 0.3, 0.3};
  box.color = Eigen::Vector3d(0.1, 0.3, 0.9);  // blue in the file
  const std::string blue = test::temp_path("blue_box.dae");
  test::write_collada_box(blue, box);
  box.color.reset();
  const std::string plain = test::temp_path("plain_box.dae");
  test::write_collada_box(plain, box);
  auto robot = [](const std::string& mesh, const std::string& material) {
    const std::string urdf = test::write_temp_file(
        "colour_probe.urdf",
        "<robot name=\"r\"><material name=\"red\"><color rgba=\"0.9 0.1 0.1 1\"/></material>"
        "<link name=\"a\"/><link name=\"b\"><visual><geometry><mesh filename=\"" +
            mesh + "\"/></geometry>" + material +
            "</visual></link><joint name=\"j\" type=\"continuous\"><parent link=\"a\"/>"
            "<child link=\"b\"/></joint></robot>");
    RenderFrame frame;
    frame.grid = false;
    frame.robot = std::make_shared<RobotModel>(RobotModel::from_urdf_file(urdf));
    frame.poses.push_back({Eigen::VectorXd::Zero(1), 1.0f, {}});
    return frame;
  };
  OrbitCamera camera;
  camera.distance = 1.2;
  const Eigen::Vector3i named =
      centre_pixel(render(robot(blue, "<material name=\"red\"/>"), camera));
  EXPECT_GT(named[0], named[2] + 60) << named.transpose();
  const Eigen::Vector3i inline_colour = centre_pixel(render(
      robot(blue, "<material name=\"x\"><color rgba=\"0.1 0.8 0.1 1\"/></material>"), camera));
  EXPECT_GT(inline_colour[1], inline_colour[2] + 60) << inline_colour.transpose();
  const Eigen::Vector3i own = centre_pixel(render(robot(blue, ""), camera));
  EXPECT_GT(own[2], own[0] + 60) << own.transpose();
  // Neither: a light grey with its shading, never black (also for a name without colour).
  for (const std::string& material : {std::string(""), std::string("<material name=\"none\"/>")}) {
    const Eigen::Vector3i grey = centre_pixel(render(robot(plain, material), camera));
    EXPECT_GT(grey.minCoeff(), 100) << grey.transpose();
    EXPECT_LT(grey.maxCoeff() - grey.minCoeff(), 25) << grey.transpose();
  }
}

}  // namespace
}  // namespace isoemp
