#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace isoemp::test {

// Forward kinematics by orocos-kdl from the URDF through kdl_parser: an implementation
// independent of ours, for tests only.
class KdlOracle {
 public:
  KdlOracle(const std::string& urdf_path, const std::string& base, const std::string& tip);
  ~KdlOracle();
  int dof() const;
  Eigen::Isometry3d tip_pose(const Eigen::VectorXd& q) const;
  // Joint torques by KDL's ChainIdSolver_RNE (URDF inertials, no external wrench).
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& qdd,
                                   const Eigen::Vector3d& gravity) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isoemp::test
