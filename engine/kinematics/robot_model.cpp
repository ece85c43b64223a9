#include "kinematics/robot_model.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "common/error.h"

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
  for (const auto& [name, link] : model.links_) {
    if (!link->child_links.empty()) continue;
    const int depth = depth_of.count(name) ? depth_of[name] : -1;
    if (depth > best) {
      best = depth;
      best_leaves = {name};
    } else if (depth == best) {
      best_leaves.push_back(name);
    }
  }
  if (best <= 0) throw Error(source + ": the robot has no movable joint");
  if (best_leaves.size() > 1) {
    std::string names;
    for (const auto& leaf : best_leaves) names += (names.empty() ? "" : ", ") + leaf;
    throw Error(source + ": branching tree, the leaves " + names + " all end chains of " +
                std::to_string(best) + " movable joints; choose one with the tip link");
  }
  return best_leaves.front();
}

// A mesh reference made into a file path: package://name/rest is looked up on
// ROS_PACKAGE_PATH (each entry either the package itself or a folder holding it), a
// relative path is taken from the URDF's folder.
std::string resolve_mesh(const std::string& uri, const std::string& source) {
  namespace fs = std::filesystem;
  const std::string base = fs::path(source).parent_path().string();
  if (uri.rfind("file://", 0) == 0) return uri.substr(7);
  if (uri.rfind("package://", 0) == 0) {
    const std::string rest = uri.substr(10);
    const auto slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    const char* env = std::getenv("ROS_PACKAGE_PATH");
    std::stringstream dirs(env ? env : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
      if (dir.empty()) continue;
      for (const fs::path& candidate : {fs::path(dir) / package, fs::path(dir)}) {
        if (candidate.filename() == package && fs::exists(candidate / inside)) {
          return (candidate / inside).string();
        }
      }
    }
    // The URDF's own tree: <package>/urdf/robot.urdf next to <package>/meshes.
    for (fs::path up = fs::path(source).parent_path(); !up.empty() && up != up.parent_path();
         up = up.parent_path()) {
      if (up.filename() == package && fs::exists(up / inside)) return (up / inside).string();
    }
    throw Error(source + ": mesh '" + uri + "': package '" + package +
                "' not found on ROS_PACKAGE_PATH");
  }
  if (!uri.empty() && uri[0] == '/') return uri;
  return (fs::path(base) / uri).lexically_normal().string();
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

void read_shapes(const urdf::Link& link, const std::string& source, ChainLink& out) {
  for (const auto& visual : link.visual_array) {
    if (!visual || !visual->geometry) continue;
    LinkShape shape = to_shape(*visual->geometry, visual->origin, source);
    if (visual->material) {
      const urdf::Color& c = visual->material->color;
      shape.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
    }
    out.visuals.push_back(shape);
  }
  for (const auto& collision : link.collision_array) {
    if (!collision || !collision->geometry) continue;
    out.collisions.push_back(to_shape(*collision->geometry, collision->origin, source));
  }
}

}  // namespace

RobotModel RobotModel::from_urdf_file(const std::string& path, const std::string& base_link,
                                      const std::string& tip_link) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open URDF file");
  std::stringstream text;
  text << in.rdbuf();
  return from_urdf_string(text.str(), path, base_link, tip_link);
}

RobotModel RobotModel::from_urdf_string(const std::string& xml, const std::string& source,
                                        const std::string& base_link, const std::string& tip_link) {
  const urdf::ModelInterfaceSharedPtr urdf_model = parse(xml, source);
  const urdf::ModelInterface& m = *urdf_model;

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
    if (uj->mimic) {
      throw Error(source + ": joint '" + uj->name +
                  "' on the chain mimics another joint; mimic joints are not supported");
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
    joint.origin_is_translation = joint.origin.linear().isIdentity(0.0);
    for (int k = 0; k < 3; ++k) {
      if (std::abs(std::abs(joint.axis[k]) - 1.0) == 0.0) joint.principal_axis = k;
    }
    if (uj->type == urdf::Joint::CONTINUOUS) {
      joint.type = JointType::kContinuous;
      joint.lower = -std::numeric_limits<double>::infinity();
      joint.upper = std::numeric_limits<double>::infinity();
    } else {
      joint.type =
          uj->type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
      if (!uj->limits) throw Error(source + ": joint '" + uj->name + "' has no <limit>");
      joint.lower = uj->limits->lower;
      joint.upper = uj->limits->upper;
      if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper)) {
        throw Error(source + ": joint '" + uj->name + "': <limit> lower and upper must be finite");
      }
      if (!(joint.lower <= joint.upper)) {
        throw Error(source + ": joint '" + uj->name + "' has lower limit above upper limit");
      }
    }
    if (uj->limits) {
      joint.velocity = uj->limits->velocity;
      joint.effort = uj->limits->effort;
      if (!std::isfinite(joint.velocity) || !std::isfinite(joint.effort)) {
        throw Error(source + ": joint '" + uj->name +
                    "': <limit> velocity and effort must be finite");
      }
    }
    robot.joints_.push_back(joint);
  }
  if (robot.joints_.empty()) {
    throw Error(source + ": no movable joint between '" + robot.base_link_ + "' and '" +
                robot.tip_link_ + "'");
  }
  robot.tip_offset_ = pending;
  robot.end_offset_ = robot.tip_offset_ * robot.tool_;

  // Every link whose pose the chain determines: follow chain joints and fixed joints.
  std::map<std::string, int> joint_index;
  for (int i = 0; i < robot.dof(); ++i) joint_index[robot.joints_[i].name] = i;
  std::function<void(const urdf::Link&, int, const Eigen::Isometry3d&)> attach =
      [&](const urdf::Link& link, int joint, const Eigen::Isometry3d& offset) {
        ChainLink chain_link{link.name, joint, offset, {}, {}};
        read_shapes(link, source, chain_link);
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
