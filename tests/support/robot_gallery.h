#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

namespace isoemp::test {

// One box as a vendor's Collada exporter writes it. `centre` and `size` are where the box
// must land in the URDF link frame (metres, z up) when the file is read as RViz reads it:
// coordinates as the file gives them, times the unit, plus the node offset, never turned by
// the up axis. Faces carry their own normals (flat, as the URDF primitive box).
struct ColladaBox {
  Eigen::Vector3d size = Eigen::Vector3d(0.1, 0.1, 0.1);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  std::string up_axis = "Z_UP";
  double unit = 1.0;                                      // Collada <unit meter="...">
  Eigen::Vector3d node_offset = Eigen::Vector3d::Zero();  // <translate> of the node [m]
  std::optional<Eigen::Vector3d> color;                   // the file's own material
};
void write_collada_box(const std::string& path, const ColladaBox& box);
// The same box as an ASCII STL (no colour).
void write_stl_box(const std::string& path, const Eigen::Vector3d& size,
                   const Eigen::Vector3d& centre);

// A vendor-style robot description package written under `root`, as a ROS workspace holds
// it: root/src/gallery_description/{package.xml, urdf/, meshes/visual/*.dae,
// meshes/collision/*.stl}. The folder is named gallery_pkg; only package.xml names it
// gallery_description, so package:// must read the manifest or climb from the URDF.
// The robot: base, four revolute joints, a hand with a branching gripper whose right finger
// mimics the left (multiplier 0.5, offset 0.002), and a fixed tcp. Visuals Z_UP Collada
// (one in millimetres, one with a node offset, one with its own colour, one Y_UP), STL
// collisions, robot-level named materials, one inline material, one visual uncoloured.
struct Gallery {
  std::string package_dir;       // .../src/gallery_pkg
  std::string urdf;              // the vendor URDF (package:// Collada visuals, STL collision)
  std::string urdf_stl_visuals;  // the same with STL visuals
  std::string urdf_collada_collision;  // the same with the Collada files as collision too
  std::string urdf_primitives;         // the same boxes as URDF <box> primitives
};
Gallery write_gallery(const std::string& root);

}  // namespace isoemp::test
