#include "support/robot_gallery.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "geometry/triangle_mesh.h"

namespace isoemp::test {
namespace {

namespace fs = std::filesystem;

// make_box's faces, its corners computed in double at `centre`: the Collada and the STL
// writer print the same decimals, so that both files give the same floats.
struct DoubleBox {
  std::vector<Eigen::Vector3d> positions, normals;
  std::vector<std::uint32_t> indices;
};
DoubleBox box_mesh(const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
  const TriangleMesh m = make_box(size);
  DoubleBox b;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const Eigen::Vector3d sign = m.positions[i].cast<double>().cwiseSign();
    b.positions.push_back(centre + sign.cwiseProduct(0.5 * size));
    b.normals.push_back(m.normals[i].cast<double>());
  }
  b.indices = m.indices;
  return b;
}

std::string numbers(const std::vector<double>& v) {
  std::ostringstream s;
  s.precision(17);
  for (size_t i = 0; i < v.size(); ++i) s << (i ? " " : "") << v[i];
  return s.str();
}

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

}  // namespace

void write_collada_box(const std::string& path, const ColladaBox& box) {
  // The file's coordinates are the link frame's, in file units, relative to the node.
  const DoubleBox m = box_mesh(box.size, box.centre - box.node_offset);
  std::vector<double> positions, normals;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      positions.push_back(m.positions[i][k] / box.unit);
      normals.push_back(m.normals[i][k]);
    }
  }
  std::ostringstream p;
  for (std::uint32_t index : m.indices) p << index << ' ' << index << ' ';
  const Eigen::Vector3d t = box.node_offset / box.unit;
  const Eigen::Vector3d c = box.color.value_or(Eigen::Vector3d::Zero());
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
    << "  <asset><contributor><authoring_tool>isoemp tests</authoring_tool></contributor>"
    << "<unit name=\"unit\" meter=\"" << box.unit << "\"/><up_axis>" << box.up_axis
    << "</up_axis></asset>\n";
  if (box.color) {
    x << "  <library_effects><effect id=\"paint-effect\"><profile_COMMON><technique sid=\"common\">"
      << "<phong><diffuse><color>" << c.x() << ' ' << c.y() << ' ' << c.z()
      << " 1</color></diffuse></phong></technique></profile_COMMON></effect></library_effects>\n"
      << "  <library_materials><material id=\"paint\" name=\"paint\">"
      << "<instance_effect url=\"#paint-effect\"/></material></library_materials>\n";
  }
  x << "  <library_geometries><geometry id=\"box\" name=\"box\"><mesh>\n"
    << "    <source id=\"box-positions\"><float_array id=\"box-positions-array\" count=\""
    << positions.size() << "\">" << numbers(positions) << "</float_array><technique_common>"
    << "<accessor source=\"#box-positions-array\" count=\"" << positions.size() / 3
    << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
    << "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
    << "    <source id=\"box-normals\"><float_array id=\"box-normals-array\" count=\""
    << normals.size() << "\">" << numbers(normals) << "</float_array><technique_common>"
    << "<accessor source=\"#box-normals-array\" count=\"" << normals.size() / 3
    << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
    << "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
    << "    <vertices id=\"box-vertices\"><input semantic=\"POSITION\" source=\"#box-positions\"/>"
    << "</vertices>\n"
    << "    <triangles " << (box.color ? "material=\"paint-material\" " : "") << "count=\""
    << m.indices.size() / 3 << "\"><input semantic=\"VERTEX\" source=\"#box-vertices\" "
    << "offset=\"0\"/><input semantic=\"NORMAL\" source=\"#box-normals\" offset=\"1\"/><p>"
    << p.str() << "</p></triangles>\n"
    << "  </mesh></geometry></library_geometries>\n"
    << "  <library_visual_scenes><visual_scene id=\"scene\" name=\"scene\">"
    << "<node id=\"part\" name=\"part\" type=\"NODE\"><translate>" << t.x() << ' ' << t.y() << ' '
    << t.z() << "</translate><instance_geometry url=\"#box\">";
  if (box.color) {
    x << "<bind_material><technique_common><instance_material symbol=\"paint-material\" "
      << "target=\"#paint\"/></technique_common></bind_material>";
  }
  x << "</instance_geometry></node></visual_scene></library_visual_scenes>\n"
    << "  <scene><instance_visual_scene url=\"#scene\"/></scene>\n</COLLADA>\n";
  write_text(path, x.str());
}

void write_stl_box(const std::string& path, const Eigen::Vector3d& size,
                   const Eigen::Vector3d& centre) {
  const DoubleBox m = box_mesh(size, centre);
  std::ostringstream s;
  s.precision(17);
  s << "solid box\n";
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    const Eigen::Vector3d& n = m.normals[m.indices[i]];
    s << "facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\nouter loop\n";
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& v = m.positions[m.indices[i + k]];
      s << "vertex " << v.x() << ' ' << v.y() << ' ' << v.z() << "\n";
    }
    s << "endloop\nendfacet\n";
  }
  s << "endsolid box\n";
  write_text(path, s.str());
}

Gallery write_gallery(const std::string& root) {
  struct Part {
    std::string link;
    Eigen::Vector3d size, centre;
    ColladaBox collada;
    std::string material;  // URDF: "" none, "name" robot-level, "rgba ..." inline
  };
  auto collada = [](const std::string& up, double unit, const Eigen::Vector3d& offset,
                    std::optional<Eigen::Vector3d> color = std::nullopt) {
    ColladaBox b;
    b.up_axis = up;
    b.unit = unit;
    b.node_offset = offset;
    b.color = color;
    return b;
  };
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  std::vector<Part> parts = {
      {"base_link", {0.2, 0.2, 0.1}, {0, 0, 0.05}, collada("Z_UP", 1.0, none), "dark"},
      {"link1", {0.08, 0.08, 0.3}, {0, 0, 0.15}, collada("Z_UP", 0.001, none), "orange"},
      {"link2",
       {0.0625, 0.0625, 0.375},  // binary fractions: the node offset adds without rounding
       {0, 0, 0.1875},
       collada("Z_UP", 1.0, {0.0625, 0, 0.125}),
       "rgba 0.9 0.9 0.92 1"},
      {"link3",
       {0.05, 0.05, 0.3},
       {0, 0, 0.15},
       collada("Y_UP", 1.0, none, Eigen::Vector3d(0.2, 0.45, 0.8)),
       ""},
      {"link4", {0.06, 0.06, 0.08}, {0, 0, 0.04}, collada("Z_UP", 1.0, none), ""},
      {"hand", {0.06, 0.16, 0.03}, {0, 0, 0.015}, collada("Z_UP", 0.01, {0, 0.02, 0}), "dark"},
      {"left_finger", {0.02, 0.015, 0.05}, {0, 0.01, 0.025}, collada("Z_UP", 1.0, none), "orange"},
      {"right_finger",
       {0.02, 0.015, 0.05},
       {0, -0.01, 0.025},
       collada("Z_UP", 1.0, none),
       "orange"},
  };
  const fs::path package = fs::path(root) / "src" / "gallery_pkg";
  write_text(package / "package.xml",
             "<?xml version=\"1.0\"?>\n<package format=\"3\">\n  <name>gallery_description"
             "</name>\n  <version>1.0.0</version>\n  <description>isoemp test robot"
             "</description>\n</package>\n");
  for (Part& part : parts) {
    part.collada.size = part.size;
    part.collada.centre = part.centre;
    write_collada_box((package / "meshes" / "visual" / (part.link + ".dae")).string(),
                      part.collada);
    write_stl_box((package / "meshes" / "collision" / (part.link + ".stl")).string(), part.size,
                  part.centre);
  }
  enum class Kind { kVendor, kStlVisuals, kColladaCollision, kPrimitives };
  auto urdf = [&](Kind kind) {
    auto mesh = [](const std::string& uri) { return "<mesh filename=\"" + uri + "\"/>"; };
    std::ostringstream u;
    u << "<?xml version=\"1.0\"?>\n<!-- A vendor-style description written by isoemp's tests "
         "-->\n<robot name=\"gallery_arm\">\n"
      << "  <material name=\"dark\"><color rgba=\"0.25 0.25 0.3 1\"/></material>\n"
      << "  <material name=\"orange\"><color rgba=\"1 0.5 0.1 1\"/></material>\n";
    for (const Part& part : parts) {
      std::ostringstream box;
      box << "<box size=\"" << part.size.x() << ' ' << part.size.y() << ' ' << part.size.z()
          << "\"/>";
      const std::string at =
          "<origin xyz=\"" + numbers({part.centre.x(), part.centre.y(), part.centre.z()}) + "\"/>";
      const std::string dae = "package://gallery_description/meshes/visual/" + part.link + ".dae";
      const std::string stl =
          "package://gallery_description/meshes/collision/" + part.link + ".stl";
      std::string visual, collision;
      switch (kind) {
        case Kind::kVendor:
          visual = mesh(dae);
          collision = mesh(stl);
          break;
        case Kind::kStlVisuals:
          visual = mesh(stl);
          collision = mesh(stl);
          break;
        case Kind::kColladaCollision:
          visual = mesh(dae);
          collision = mesh(dae);
          break;
        case Kind::kPrimitives:
          visual = at + "<geometry>" + box.str() + "</geometry>";
          collision = visual;
          break;
      }
      if (kind != Kind::kPrimitives) {
        visual = "<geometry>" + visual + "</geometry>";
        collision = "<geometry>" + collision + "</geometry>";
      }
      std::string material;
      if (part.material.rfind("rgba ", 0) == 0) {
        material = "<material name=\"" + part.link + "_paint\"><color rgba=\"" +
                   part.material.substr(5) + "\"/></material>";
      } else if (!part.material.empty()) {
        material = "<material name=\"" + part.material + "\"/>";
      } else if (kind != Kind::kVendor && kind != Kind::kColladaCollision && part.collada.color) {
        // The mesh's own colour, given to the formats that carry none.
        const Eigen::Vector3d& c = *part.collada.color;
        material = "<material name=\"" + part.link + "_mesh_colour\"><color rgba=\"" +
                   numbers({c.x(), c.y(), c.z(), 1.0}) + "\"/></material>";
      }
      u << "  <link name=\"" << part.link << "\">\n    <visual>" << visual << material
        << "</visual>\n    <collision>" << collision << "</collision>\n"
        << "    <inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
           "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>\n  </link>\n";
    }
    u << "  <link name=\"gallery_tcp\"/>\n";
    auto joint = [&](const std::string& name, const std::string& type, const std::string& parent,
                     const std::string& child, const std::string& xyz, const std::string& axis,
                     const std::string& limit, const std::string& extra = "") {
      u << "  <joint name=\"" << name << "\" type=\"" << type << "\"><parent link=\"" << parent
        << "\"/><child link=\"" << child << "\"/><origin xyz=\"" << xyz << "\" rpy=\"0 0 0\"/>";
      if (!axis.empty()) u << "<axis xyz=\"" << axis << "\"/>";
      if (!limit.empty()) u << "<limit " << limit << "/>";
      u << extra << "</joint>\n";
    };
    const std::string arm = "lower=\"-2.8\" upper=\"2.8\" velocity=\"2\" effort=\"50\"";
    joint("joint1", "revolute", "base_link", "link1", "0 0 0.1", "0 0 1", arm);
    joint("joint2", "revolute", "link1", "link2", "0 0 0.3", "0 1 0", arm);
    joint("joint3", "revolute", "link2", "link3", "0 0 0.35", "0 1 0", arm);
    joint("joint4", "revolute", "link3", "link4", "0 0 0.3", "0 0 1", arm);
    joint("hand_joint", "fixed", "link4", "hand", "0 0 0.08", "", "");
    const std::string finger = "lower=\"0\" upper=\"0.04\" velocity=\"0.2\" effort=\"20\"";
    joint("finger_joint1", "prismatic", "hand", "left_finger", "0 0 0.03", "0 1 0", finger);
    joint("finger_joint2", "prismatic", "hand", "right_finger", "0 0 0.03", "0 -1 0", finger,
          "<mimic joint=\"finger_joint1\" multiplier=\"0.5\" offset=\"0.002\"/>");
    joint("tcp_joint", "fixed", "hand", "gallery_tcp", "0 0 0.1", "", "");
    u << "</robot>\n";
    return u.str();
  };
  Gallery g;
  g.package_dir = package.string();
  const std::pair<std::string*, Kind> files[] = {
      {&g.urdf, Kind::kVendor},
      {&g.urdf_stl_visuals, Kind::kStlVisuals},
      {&g.urdf_collada_collision, Kind::kColladaCollision},
      {&g.urdf_primitives, Kind::kPrimitives}};
  const char* names[] = {"gallery_arm.urdf", "gallery_arm_stl.urdf",
                         "gallery_arm_collada_collision.urdf", "gallery_arm_primitives.urdf"};
  for (int i = 0; i < 4; ++i) {
    const fs::path path = package / "urdf" / names[i];
    write_text(path, urdf(files[i].second));
    *files[i].first = path.string();
  }
  return g;
}

}  // namespace isoemp::test
