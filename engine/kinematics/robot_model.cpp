#include "kinematics/robot_model.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "common/error.h"
#include "common/text_file.h"

namespace isoemp {
namespace {

// urdfdom reports why a parse failed through console_bridge; keep the first error so that
// our one-line message can carry it instead of letting it spill onto stderr.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) {
      first_error = text;
    }
  }
  std::string first_error;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

bool is_movable(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
         joint.type == urdf::Joint::PRISMATIC;
}

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& source) {
  CapturingOutputHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  std::string exception_text;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    exception_text = e.what();
  }
  console_bridge::useOutputHandler(previous);
  if (!model) {
    std::string why = !handler.first_error.empty() ? handler.first_error : exception_text;
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    throw Error(source + ": not a valid URDF" + (why.empty() ? "" : " (" + why + ")"));
  }
  // urdfdom accepts joints that close a loop (a link its own ancestor) as long as some other
  // link is the root; walking up from such a link would never end. Its child lists then hold
  // each other: cut them, or the model would never be freed.
  // A link that is a child of two joints keeps only its last parent but stays in both child
  // lists, so also every child must name its parent as that parent.
  for (const auto& [name, link] : model->links_) {
    urdf::LinkConstSharedPtr up = link;
    for (size_t steps = 0; up && steps <= model->links_.size(); ++steps) up = up->getParent();
    bool consistent = true;
    for (const auto& child : link->child_links) {
      consistent = consistent && child && child->getParent() == link;
    }
    if (up || !consistent) {
      for (auto& [other, l] : model->links_) {
        l->child_links.clear();
        l->child_joints.clear();
      }
      throw Error(source + ": the joints form a loop through link '" + name +
                  "' (a URDF is a tree: every link the child of one joint at most)");
    }
  }
  return model;
}

// Number of movable joints from the root to each link.
void count_movable(const urdf::Link& link, int depth, std::map<std::string, int>& depth_of) {
  depth_of[link.name] = depth;
  for (const auto& child : link.child_links) {
    const bool movable = child->parent_joint && is_movable(*child->parent_joint);
    count_movable(*child, depth + (movable ? 1 : 0), depth_of);
  }
}

std::string default_tip(const urdf::ModelInterface& model, const std::string& source) {
  std::map<std::string, int> depth_of;
  count_movable(*model.getRoot(), 0, depth_of);
  int best = -1;
  std::vector<std::string> best_leaves;
  std::vector<std::pair<int, std::string>> leaves;
  for (const auto& [name, link] : model.links_) {
    if (!link->child_links.empty()) continue;
    const int depth = depth_of.count(name) ? depth_of[name] : -1;
    leaves.emplace_back(-depth, name);
    if (depth > best) {
      best = depth;
      best_leaves = {name};
    } else if (depth == best) {
      best_leaves.push_back(name);
    }
  }
  if (best <= 0) throw Error(source + ": the robot has no movable joint");
  if (best_leaves.size() > 1) {
    // Every leaf with the length of its chain, longest first: the user picks the tip.
    std::sort(leaves.begin(), leaves.end());
    std::string names;
    for (const auto& [minus_depth, leaf] : leaves) {
      names += (names.empty() ? "" : ", ") + leaf + " (" + std::to_string(-minus_depth) + ")";
    }
    throw Error(source + ": branching tree, " + std::to_string(best_leaves.size()) +
                " leaves end chains of " + std::to_string(best) +
                " movable joints; choose one as the tip link (--tip, or robot.tip_link in a "
                "scene). Leaves (movable joints from the root): " +
                names);
  }
  return best_leaves.front();
}

namespace fs = std::filesystem;

std::vector<std::string> split_path_list(const char* env) {
  std::vector<std::string> out;
  std::stringstream dirs(env ? env : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (!dir.empty()) out.push_back(dir);
  }
  return out;
}

// The <name> of a ROS package.xml, or "" when there is none.
std::string package_xml_name(const fs::path& folder) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile((folder / "package.xml").string().c_str()) != tinyxml2::XML_SUCCESS) return "";
  const tinyxml2::XMLElement* root = doc.FirstChildElement("package");
  const tinyxml2::XMLElement* name = root ? root->FirstChildElement("name") : nullptr;
  if (!name || !name->GetText()) return "";
  std::string text = name->GetText();
  text.erase(0, text.find_first_not_of(" \t\r\n"));
  text.erase(text.find_last_not_of(" \t\r\n") + 1);
  return text;
}

// rospack's crawl of one ROS_PACKAGE_PATH entry: a folder is package NAME when it is named
// NAME or its package.xml names it; the crawl does not descend into packages.
std::string find_ros_package(const fs::path& dir, const std::string& package, int depth) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "";
  if (dir.filename().empty()) return find_ros_package(dir.parent_path(), package, depth);
  const bool has_manifest = fs::exists(dir / "package.xml", ec);
  if (dir.filename() == package || (has_manifest && package_xml_name(dir) == package)) {
    return dir.string();
  }
  if (has_manifest || depth == 0) return "";
  std::vector<fs::path> children;
  for (fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!name.empty() && name[0] != '.' && it->is_directory(ec)) children.push_back(it->path());
  }
  std::sort(children.begin(), children.end());  // the same answer on every file system
  for (const fs::path& child : children) {
    const std::string found = find_ros_package(child, package, depth - 1);
    if (!found.empty()) return found;
  }
  return "";
}

// A mesh reference made into a file path, as ROS resolves it. package://NAME/rest is looked
// up on ROS_PACKAGE_PATH (a folder named NAME, or whose package.xml names it), then on
// AMENT_PREFIX_PATH (PREFIX/share/NAME), then in the URDF's own folders upward (a folder
// NAME beside them, or the folder itself: a description copied out of its workspace).
// file:// URIs and plain paths (relative to the URDF's folder) are files. A mesh that cannot
// be found is an Error naming the URI and every place searched.
std::string resolve_mesh(const std::string& uri, const std::string& source) {
  const fs::path urdf_dir = fs::absolute(fs::path(source)).parent_path();
  std::vector<std::string> searched;
  auto found = [&](const fs::path& candidate) {
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return true;
    searched.push_back(candidate.lexically_normal().string());
    return false;
  };
  auto fail = [&]() -> std::string {
    std::string places;
    for (const auto& p : searched) places += (places.empty() ? "" : ", ") + p;
    throw Error(source + ": mesh '" + uri + "' not found; searched " + places);
  };
  if (uri.rfind("package://", 0) == 0) {
    const std::string rest = uri.substr(10);
    const auto slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    const std::vector<std::string> ros = split_path_list(std::getenv("ROS_PACKAGE_PATH"));
    for (const std::string& dir : ros) {
      // The usual layout first (share/NAME, src/NAME), without reading any manifest.
      std::error_code ec;
      const fs::path direct = fs::path(dir) / package;
      const std::string folder =
          fs::is_directory(direct, ec) ? direct.string() : find_ros_package(dir, package, 6);
      if (!folder.empty() && found(fs::path(folder) / inside)) {
        return (fs::path(folder) / inside).lexically_normal().string();
      }
    }
    if (ros.empty()) searched.push_back("ROS_PACKAGE_PATH (unset)");
    if (searched.empty()) searched.push_back("ROS_PACKAGE_PATH (no package " + package + ")");
    const std::vector<std::string> ament = split_path_list(std::getenv("AMENT_PREFIX_PATH"));
    for (const std::string& prefix : ament) {
      const fs::path candidate = fs::path(prefix) / "share" / package / inside;
      if (found(candidate)) return candidate.lexically_normal().string();
    }
    if (ament.empty()) searched.push_back("AMENT_PREFIX_PATH (unset)");
    for (fs::path up = urdf_dir; !up.empty(); up = up.parent_path()) {
      for (const fs::path& candidate : {up / package / inside, up / inside}) {
        if (found(candidate)) return candidate.lexically_normal().string();
      }
      if (up == up.parent_path()) break;
    }
    return fail();
  }
  fs::path file = uri.rfind("file://", 0) == 0 ? fs::path(uri.substr(7)) : fs::path(uri);
  if (file.is_relative()) file = urdf_dir / file;
  if (!found(file)) return fail();
  return file.lexically_normal().string();
}

LinkShape to_shape(const urdf::Geometry& g, const urdf::Pose& origin, const std::string& source) {
  LinkShape shape;
  shape.origin = to_isometry(origin);
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(g);
      shape.type = LinkShape::Type::kBox;
      shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(g);
      shape.type = LinkShape::Type::kCylinder;
      shape.radius = cyl.radius;
      shape.length = cyl.length;
      break;
    }
    case urdf::Geometry::SPHERE:
      shape.type = LinkShape::Type::kSphere;
      shape.radius = static_cast<const urdf::Sphere&>(g).radius;
      break;
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(g);
      shape.type = LinkShape::Type::kMesh;
      shape.mesh = resolve_mesh(mesh.filename, source);
      shape.scale = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      break;
    }
  }
  return shape;
}

// Which visuals carry a colour of their own. urdfdom gives a material without <color> (a
// name only, or a texture) as black, indistinguishable from a black one; the XML tells.
struct MaterialColors {
  std::set<std::string> named;                              // materials defined with a <color>
  std::map<std::string, std::vector<bool>> inline_of;       // per link, per <visual>: has <color>
  std::map<std::string, std::vector<std::string>> name_of;  // per link, per <visual>

  explicit MaterialColors(const std::string& xml) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) return;
    const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
    if (!robot) return;
    auto note = [&](const tinyxml2::XMLElement* material) {
      const bool has = material && material->FirstChildElement("color");
      const char* name = material ? material->Attribute("name") : nullptr;
      if (has && name) named.insert(name);
      return has;
    };
    for (auto* m = robot->FirstChildElement("material"); m; m = m->NextSiblingElement("material"))
      note(m);
    for (auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
      const char* link = l->Attribute("name");
      if (!link) continue;
      for (auto* v = l->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual")) {
        const tinyxml2::XMLElement* material = v->FirstChildElement("material");
        inline_of[link].push_back(note(material));
        const char* name = material ? material->Attribute("name") : nullptr;
        name_of[link].push_back(name ? name : "");
      }
    }
  }
  bool has_color(const std::string& link, size_t visual) const {
    const auto in = inline_of.find(link);
    if (in != inline_of.end() && visual < in->second.size() && in->second[visual]) return true;
    const auto nm = name_of.find(link);
    return nm != name_of.end() && visual < nm->second.size() && named.count(nm->second[visual]);
  }
};

void read_shapes(const urdf::Link& link, const std::string& source, const MaterialColors& colors,
                 ChainLink& out) {
  for (size_t k = 0; k < link.visual_array.size(); ++k) {
    const auto& visual = link.visual_array[k];
    if (!visual || !visual->geometry) continue;
    LinkShape shape = to_shape(*visual->geometry, visual->origin, source);
    if (visual->material && colors.has_color(link.name, k)) {
      const urdf::Color& c = visual->material->color;
      shape.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
      shape.has_material = true;
    }
    out.visuals.push_back(shape);
  }
  for (const auto& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    out.collisions.push_back(to_shape(*collision->geometry, collision->origin, source));
  }
  if (link.inertial) {
    const urdf::Inertial& in = *link.inertial;
    const Eigen::Isometry3d frame = to_isometry(in.origin);
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    out.has_inertial = true;
    out.mass = in.mass;
    out.com = frame.translation();
    out.inertia = frame.linear() * I * frame.linear().transpose();
  }
}

}  // namespace

RobotModel RobotModel::from_urdf_file(const std::string& path, const std::string& base_link,
                                      const std::string& tip_link) {
  return from_urdf_string(read_file_text(path, "URDF file"), path, base_link, tip_link);
}

RobotModel RobotModel::from_urdf_string(const std::string& xml, const std::string& source,
                                        const std::string& base_link, const std::string& tip_link) {
  const urdf::ModelInterfaceSharedPtr urdf_model = parse(xml, source);
  const urdf::ModelInterface& m = *urdf_model;

  // A <mimic> must name a joint of the robot, on the chain or not.
  for (const auto& [name, uj] : m.joints_) {
    if (uj->mimic && !m.getJoint(uj->mimic->joint_name)) {
      throw Error(source + ": joint '" + name + "' mimics joint '" + uj->mimic->joint_name +
                  "', which the URDF does not have");
    }
  }
  const MaterialColors colors(xml);

  RobotModel robot;
  robot.name_ = m.getName();
  robot.source_ = source;
  robot.base_link_ = base_link.empty() ? m.getRoot()->name : base_link;
  robot.tip_link_ = tip_link.empty() ? default_tip(m, source) : tip_link;
  for (const std::string* link : {&robot.base_link_, &robot.tip_link_}) {
    if (!m.getLink(*link)) throw Error(source + ": unknown link '" + *link + "'");
  }

  // Walk up from the tip to the base; the path is the chain.
  std::vector<urdf::JointConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr link = m.getLink(robot.tip_link_); link->name != robot.base_link_;
       link = link->getParent()) {
    if (!link->getParent()) {
      throw Error(source + ": link '" + robot.base_link_ + "' is not an ancestor of tip link '" +
                  robot.tip_link_ + "'");
    }
    path.push_back(link->parent_joint);
  }
  std::reverse(path.begin(), path.end());

  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed joints not yet folded
  for (const auto& uj : path) {
    const Eigen::Isometry3d origin = to_isometry(uj->parent_to_joint_origin_transform);
    if (!origin.matrix().allFinite()) {
      throw Error(source + ": joint '" + uj->name + "': <origin> is not finite");
    }
    if (uj->type == urdf::Joint::FIXED) {
      pending = pending * origin;
      continue;
    }
    if (!is_movable(*uj)) {
      throw Error(source + ": joint '" + uj->name +
                  "' on the chain is floating or planar; only revolute, continuous, prismatic "
                  "and fixed joints are supported");
    }
    // A mimic joint is not a variable of its own: it moves by multiplier * q + offset, q the
    // value of the joint it mimics (followed through mimics of mimics). That joint's value is
    // the chain's variable here, with its limits; it must lie off the chain (a Panda's second
    // finger follows the first, on a sibling branch).
    urdf::JointConstSharedPtr variable = uj;
    double multiplier = 1.0, offset = 0.0;
    for (int hops = 0; variable->mimic; ++hops) {
      const urdf::JointConstSharedPtr master = m.getJoint(variable->mimic->joint_name);
      if (hops > static_cast<int>(m.joints_.size()) || master == uj) {
        throw Error(source + ": joint '" + uj->name + "': its <mimic> joints form a loop");
      }
      offset = variable->mimic->multiplier * offset + variable->mimic->offset;
      multiplier *= variable->mimic->multiplier;
      variable = master;
    }
    if (variable != uj) {
      for (const auto& other : path) {
        if (other == variable) {
          throw Error(source + ": joint '" + uj->name + "' mimics joint '" + variable->name +
                      "' on the same chain; only a mimic joint whose source joint lies off the "
                      "chain is followed (choose another base or tip link)");
        }
      }
    }
    Joint joint;
    joint.name = uj->name;
    joint.child_link = uj->child_link_name;
    joint.origin = pending * origin;
    pending = Eigen::Isometry3d::Identity();
    joint.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
    if (!joint.axis.allFinite() || joint.axis.norm() > 1e150) {
      throw Error(source + ": joint '" + uj->name + "': <axis> is not finite");
    }
    if (joint.axis.norm() < 1e-12)
      throw Error(source + ": joint '" + uj->name + "' has a zero axis");
    joint.axis.normalize();
    for (int k = 0; k < 3; ++k) {
      if (std::abs(std::abs(joint.axis[k]) - 1.0) == 0.0) joint.principal_axis = k;
    }
    if (variable != uj) {
      joint.mimics = variable->name;
      joint.multiplier = multiplier;
      const Eigen::Isometry3d rest =
          uj->type == urdf::Joint::PRISMATIC
              ? Eigen::Isometry3d(Eigen::Translation3d(offset * joint.axis))
              : Eigen::Isometry3d(Eigen::AngleAxisd(offset, joint.axis));
      joint.origin = joint.origin * rest;
    }
    joint.origin_shortcuts = shortcuts_of(joint.origin);
    if (variable->type == urdf::Joint::CONTINUOUS) {
      joint.type =
          uj->type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kContinuous;
      joint.lower = -std::numeric_limits<double>::infinity();
      joint.upper = std::numeric_limits<double>::infinity();
    } else {
      joint.type =
          uj->type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
      if (!variable->limits)
        throw Error(source + ": joint '" + variable->name + "' has no <limit>");
      joint.lower = variable->limits->lower;
      joint.upper = variable->limits->upper;
      if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper)) {
        throw Error(source + ": joint '" + variable->name +
                    "': <limit> lower and upper must be finite");
      }
      if (!(joint.lower <= joint.upper)) {
        throw Error(source + ": joint '" + variable->name + "' has lower limit above upper limit");
      }
    }
    if (variable->limits) {
      joint.velocity = variable->limits->velocity;
      joint.effort = variable->limits->effort;
      if (!std::isfinite(joint.velocity) || !std::isfinite(joint.effort)) {
        throw Error(source + ": joint '" + variable->name +
                    "': <limit> velocity and effort must be finite");
      }
    }
    joint.acceleration = Joint::kAccelerationPerVelocity * joint.velocity;
    robot.joints_.push_back(joint);
  }
  if (robot.joints_.empty()) {
    throw Error(source + ": no movable joint between '" + robot.base_link_ + "' and '" +
                robot.tip_link_ + "'");
  }
  robot.tip_offset_ = pending;
  robot.set_tool(robot.tool_);

  // Every link whose pose the chain determines: follow chain joints and fixed joints.
  std::map<std::string, int> joint_index;
  for (int i = 0; i < robot.dof(); ++i) joint_index[robot.joints_[i].name] = i;
  std::function<void(const urdf::Link&, int, const Eigen::Isometry3d&)> attach =
      [&](const urdf::Link& link, int joint, const Eigen::Isometry3d& offset) {
        ChainLink chain_link{link.name, joint, offset, {}, {}};
        read_shapes(link, source, colors, chain_link);
        robot.links_.push_back(std::move(chain_link));
        for (const auto& uj : link.child_joints) {
          const urdf::Link& child = *m.getLink(uj->child_link_name);
          if (uj->type == urdf::Joint::FIXED) {
            attach(child, joint, offset * to_isometry(uj->parent_to_joint_origin_transform));
          } else if (joint_index.count(uj->name)) {
            attach(child, joint_index[uj->name], Eigen::Isometry3d::Identity());
          }
        }
      };
  attach(*m.getLink(robot.base_link_), -1, Eigen::Isometry3d::Identity());
  return robot;
}

void RobotModel::set_tool(const Eigen::Isometry3d& tool) {
  tool_ = tool;
  end_offset_ = tip_offset_ * tool_;
  end_offset_shortcuts_ = shortcuts_of(end_offset_);
}

Eigen::VectorXd RobotModel::lower_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].lower;
  return v;
}

Eigen::VectorXd RobotModel::upper_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].upper;
  return v;
}

Eigen::VectorXd RobotModel::velocity_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].velocity;
  return v;
}

Eigen::VectorXd RobotModel::acceleration_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].acceleration;
  return v;
}

Eigen::VectorXd RobotModel::effort_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[i].effort;
  return v;
}

void RobotModel::check_configuration(const Eigen::VectorXd& q, const std::string& what) const {
  if (q.size() != dof()) {
    throw Error(what + ": expected " + std::to_string(dof()) + " joint values for the chain " +
                base_link_ + " -> " + tip_link_ + ", got " + std::to_string(q.size()));
  }
  for (int i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q[i]))
      throw Error(what + ": joint value " + std::to_string(i + 1) + " is not finite");
  }
}

void RobotModel::clamp(Eigen::Ref<Eigen::VectorXd> q) const {
  for (int i = 0; i < dof(); ++i)
    q[i] = std::min(std::max(q[i], joints_[i].lower), joints_[i].upper);
}

bool RobotModel::within_limits(const Eigen::VectorXd& q, double tolerance) const {
  for (int i = 0; i < dof(); ++i) {
    if (q[i] < joints_[i].lower - tolerance || q[i] > joints_[i].upper + tolerance) return false;
  }
  return true;
}

}  // namespace isoemp
