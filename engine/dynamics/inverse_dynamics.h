#pragma once

#include <vector>

#include <Eigen/Core>

#include "kinematics/robot_model.h"

namespace isoemp {

// The rigid body that moves with one joint: every link riding on it (its child link and the
// links fixed to that), in the joint's child frame.
struct RigidBody {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the centre of mass
};

// Inverse dynamics of the serial chain by the recursive Newton-Euler algorithm (Luh, Walker,
// Paul 1980; Craig ch. 6) from the URDF inertials: tau = M(q) qdd + C(q, qd) qd + g(q), no
// external wrench. Gravity is given in the base frame.
class InverseDynamics {
 public:
  // Throws Error naming the URDF and joint when a joint moves no link with an <inertial>.
  explicit InverseDynamics(const RobotModel& model,
                           const Eigen::Vector3d& gravity = Eigen::Vector3d(0, 0, -9.81));

  // The chain's bodies (as the Bullet replay builds them).
  const std::vector<RigidBody>& bodies() const { return bodies_; }
  const Eigen::Vector3d& gravity() const { return gravity_; }

  // Joint torques [N m] (forces [N] for prismatic joints). Allocation-free after the first call.
  Eigen::VectorXd torques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& qdd) const;
  // Along a path q(s) at s, with dq = q'(s), ddq = q''(s): tau = m u + c x + g for the path
  // acceleration u = s'' and x = s'^2 (m = M q', c = M q'' + C(q, q') q', g the gravity
  // torques), from one placement of the frames. Allocation-free after the first call.
  void path_torques(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                    Eigen::Ref<Eigen::VectorXd> m, Eigen::Ref<Eigen::VectorXd> c,
                    Eigen::Ref<Eigen::VectorXd> g) const;
  // Torques along a sampled path: q, qd, qdd are T x dof.
  Eigen::MatrixXd torques(const Eigen::MatrixXd& q, const Eigen::MatrixXd& qd,
                          const Eigen::MatrixXd& qdd) const;

 private:
  std::vector<Joint> joints_;
  std::vector<RigidBody> bodies_;
  Eigen::Vector3d gravity_;
};

}  // namespace isoemp
