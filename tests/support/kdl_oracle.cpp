#include "support/kdl_oracle.h"

#include <stdexcept>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

namespace isoemp::test {

struct KdlOracle::Impl {
  KDL::Chain chain;
};

KdlOracle::KdlOracle(const std::string& urdf_path, const std::string& base, const std::string& tip)
    : impl_(std::make_unique<Impl>()) {
  KDL::Tree tree;
  if (!kdl_parser::treeFromFile(urdf_path, tree)) throw std::runtime_error("kdl_parser failed");
  if (!tree.getChain(base, tip, impl_->chain)) throw std::runtime_error("no KDL chain");
}

KdlOracle::~KdlOracle() = default;

int KdlOracle::dof() const { return static_cast<int>(impl_->chain.getNrOfJoints()); }

Eigen::Isometry3d KdlOracle::tip_pose(const Eigen::VectorXd& q) const {
  KDL::ChainFkSolverPos_recursive fk(impl_->chain);
  KDL::JntArray joints(dof());
  joints.data = q;
  KDL::Frame frame;
  fk.JntToCart(joints, frame);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = frame.M(r, c);
    t.translation()[r] = frame.p[r];
  }
  return t;
}

Eigen::VectorXd KdlOracle::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                            const Eigen::VectorXd& qdd,
                                            const Eigen::Vector3d& gravity) const {
  KDL::ChainIdSolver_RNE solver(impl_->chain, KDL::Vector(gravity.x(), gravity.y(), gravity.z()));
  KDL::JntArray jq(dof()), jqd(dof()), jqdd(dof()), tau(dof());
  jq.data = q;
  jqd.data = qd;
  jqdd.data = qdd;
  KDL::Wrenches external(impl_->chain.getNrOfSegments(), KDL::Wrench::Zero());
  if (solver.CartToJnt(jq, jqd, jqdd, external, tau) < 0)
    throw std::runtime_error("KDL ChainIdSolver_RNE failed");
  return tau.data;
}

}  // namespace isoemp::test
