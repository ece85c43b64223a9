#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kinematics/joint.h"
#include "kinematics/link_shape.h"

namespace isoemp {

// A link whose pose follows from the chain: it rides on movable joint `joint` (-1: the base)
// at a fixed `offset` from that joint's child frame. Used to place geometry of every link.
struct ChainLink {
  std::string name;
  int joint = -1;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  std::vector<LinkShape> visuals;  // as the URDF gives them (mesh paths resolved)
  std::vector<LinkShape> collisions;
  // The URDF <inertial>, in the link frame: mass, centre of mass and the inertia about it.
  bool has_inertial = false;
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

// The serial chain of a URDF robot from a base link to a tip link, with an optional tool
// frame after the tip. Model data only: forward kinematics writes into a workspace.
class RobotModel {
 public:
  // Empty base_link / tip_link choose the defaults: the root link, and the single leaf that
  // ends the longest chain of movable joints. Throws Error naming the file on bad input.
  static RobotModel from_urdf_file(const std::string& path, const std::string& base_link = "",
                                   const std::string& tip_link = "");
  // `source` names the text in error messages (a path or "<string>").
  static RobotModel from_urdf_string(const std::string& xml, const std::string& source,
                                     const std::string& base_link = "",
                                     const std::string& tip_link = "");

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  const std::string& base_link() const { return base_link_; }
  const std::string& tip_link() const { return tip_link_; }
  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<Joint>& joints() const { return joints_; }
  // Links rigidly attached to the base or to a chain joint (off-chain subtrees excluded).
  const std::vector<ChainLink>& links() const { return links_; }

  // Fixed transform from the last joint's child link to the tip link.
  const Eigen::Isometry3d& tip_offset() const { return tip_offset_; }
  // Tool frame after the tip link (identity unless set).
  const Eigen::Isometry3d& tool() const { return tool_; }
  void set_tool(const Eigen::Isometry3d& tool);
  // tip_offset * tool: maps the tool frame into the last joint's child frame.
  const Eigen::Isometry3d& end_offset() const { return end_offset_; }
  const FixedTransformShortcuts& end_offset_shortcuts() const { return end_offset_shortcuts_; }

  Eigen::VectorXd lower_limits() const;
  Eigen::VectorXd upper_limits() const;
  Eigen::VectorXd velocity_limits() const;
  Eigen::VectorXd acceleration_limits() const;
  Eigen::VectorXd effort_limits() const;
  // Throws Error unless q has dof() finite entries.
  void check_configuration(const Eigen::VectorXd& q, const std::string& what) const;
  // q with every bounded joint clamped to its limits.
  void clamp(Eigen::Ref<Eigen::VectorXd> q) const;
  bool within_limits(const Eigen::VectorXd& q, double tolerance = 0.0) const;

 private:
  std::string name_;
  std::string source_;
  std::string base_link_;
  std::string tip_link_;
  std::vector<Joint> joints_;
  std::vector<ChainLink> links_;
  Eigen::Isometry3d tip_offset_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d tool_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d end_offset_ = Eigen::Isometry3d::Identity();
  FixedTransformShortcuts end_offset_shortcuts_ = shortcuts_of(end_offset_);
};

}  // namespace isoemp
