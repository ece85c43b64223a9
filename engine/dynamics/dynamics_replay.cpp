#include "dynamics/dynamics_replay.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <btBulletDynamicsCommon.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "common/error.h"
#include "dynamics/cubic_hermite.h"
#include "dynamics/inverse_dynamics.h"
#include "dynamics/joint_rates.h"
#include "kinematics/forward_kinematics.h"

namespace isoemp {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

btQuaternion bt_quaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

// A link's frame for Bullet: at the centre of mass, along the principal axes (Bullet wants a
// diagonal inertia), as a rotation V of the joint's child frame and the principal moments.
struct PrincipalFrame {
  Eigen::Matrix3d V = Eigen::Matrix3d::Identity();
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
};

PrincipalFrame principal(const RigidBody& body) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(body.inertia);
  PrincipalFrame f;
  f.V = eigen.eigenvectors();
  if (f.V.determinant() < 0) f.V.col(2) = -f.V.col(2);
  // A massless-looking body (a point mass) still needs a positive inertia in Bullet.
  f.moments = eigen.eigenvalues().cwiseMax(1e-9);
  return f;
}

// The whole Bullet world for one replay; torn down in reverse order.
struct BulletWorld {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  ~BulletWorld() {
    for (auto& l : limits) world->removeMultiBodyConstraint(l.get());
    if (body) world->removeMultiBody(body.get());
  }
};

}  // namespace

DynamicsReplay replay_dynamics(const RobotModel& model, const Eigen::VectorXd& effort_in,
                               const Eigen::MatrixXd& q, double dt,
                               const ReplaySettings& settings) {
  const int n = model.dof();
  const InverseDynamics dynamics(model, settings.gravity);
  Eigen::VectorXd effort = effort_in;
  if (effort.size() == 0) {
    effort = model.effort_limits();
    for (int i = 0; i < n; ++i) {
      if (!(effort[i] > 0.0)) {
        throw Error(model.source() + ": joint '" + model.joints()[i].name +
                    "': <limit effort>: expected > 0 for the dynamics replay");
      }
    }
  }
  if (q.rows() < 2 || q.cols() != n || !(dt > 0.0)) {
    throw Error("dynamics replay: expected at least 2 samples of " + std::to_string(n) + " joints");
  }

  // The multibody: a fixed base and one link per joint, each at its body's centre of mass.
  BulletWorld w;
  w.world = std::make_unique<btMultiBodyDynamicsWorld>(&w.dispatcher, &w.broadphase, &w.solver,
                                                       &w.configuration);
  w.world->setGravity(bt(settings.gravity));
  w.body = std::make_unique<btMultiBody>(n, 0.0, btVector3(0, 0, 0), true, false);
  w.body->setBaseWorldTransform(btTransform::getIdentity());
  std::vector<PrincipalFrame> frames;
  for (int i = 0; i < n; ++i) frames.push_back(principal(dynamics.bodies()[i]));
  for (int i = 0; i < n; ++i) {
    const Joint& j = model.joints()[i];
    const RigidBody& b = dynamics.bodies()[i];
    const Eigen::Matrix3d V_parent = i > 0 ? frames[i - 1].V : Eigen::Matrix3d::Identity();
    const Eigen::Vector3d c_parent = i > 0 ? dynamics.bodies()[i - 1].com : Eigen::Vector3d::Zero();
    const Eigen::Matrix3d& V = frames[i].V;
    // This link's frame in the parent's, at q = 0; Bullet takes the inverse rotation.
    const Eigen::Matrix3d R_this_in_parent = V_parent.transpose() * j.origin.linear() * V;
    const btQuaternion parent_to_this = bt_quaternion(R_this_in_parent.transpose());
    const btVector3 parent_com_to_pivot =
        bt(V_parent.transpose() * (j.origin.translation() - c_parent));
    const btVector3 pivot_to_com = bt(V.transpose() * b.com);
    const btVector3 axis = bt(V.transpose() * j.axis);
    if (j.is_revolute()) {
      w.body->setupRevolute(i, b.mass, bt(frames[i].moments), i - 1, parent_to_this, axis,
                            parent_com_to_pivot, pivot_to_com, true);
    } else {
      w.body->setupPrismatic(i, b.mass, bt(frames[i].moments), i - 1, parent_to_this, axis,
                             parent_com_to_pivot, pivot_to_com, true);
    }
  }
  w.body->finalizeMultiDof();
  w.body->setLinearDamping(0.0);
  w.body->setAngularDamping(0.0);
  w.body->setUseGyroTerm(true);
  w.body->setMaxCoordinateVelocity(1e6);
  w.body->setHasSelfCollision(false);
  w.world->addMultiBody(w.body.get());
  for (int i = 0; i < n; ++i) {
    const Joint& j = model.joints()[i];
    if (!j.has_limits()) continue;
    w.limits.push_back(
        std::make_unique<btMultiBodyJointLimitConstraint>(w.body.get(), i, j.lower, j.upper));
    w.world->addMultiBodyConstraint(w.limits.back().get());
  }

  const Eigen::MatrixXd v = joint_velocities(q, dt);
  const double h = 1.0 / settings.rate;
  const double duration = dt * static_cast<double>(q.rows() - 1);
  const int N = static_cast<int>(std::floor(duration / h + 1e-9)) + 1;
  const double kp = settings.natural_frequency * settings.natural_frequency;
  const double kd = 2.0 * settings.natural_frequency;

  DynamicsReplay r;
  r.t.resize(N);
  r.q_sim.resize(N, n);
  r.tau.resize(N, n);
  r.executed.resize(N, 3);
  r.distance.resize(N);
  Eigen::VectorXd q_d(n), qd_d(n), qdd_d(n), q_s(n), qd_s(n);
  cubic_hermite(q, v, dt, 0.0, q_d, qd_d, qdd_d);
  for (int i = 0; i < n; ++i) {
    w.body->setJointPos(i, q_d[i]);
    w.body->setJointVel(i, qd_d[i]);
  }
  KinematicsWorkspace ws(model);
  double error_sum = 0.0;
  for (int k = 0; k < N; ++k) {
    const double time = k * h;
    cubic_hermite(q, v, dt, time, q_d, qd_d, qdd_d);
    for (int i = 0; i < n; ++i) {
      q_s[i] = w.body->getJointPos(i);
      qd_s[i] = w.body->getJointVel(i);
    }
    const Eigen::VectorXd command = qdd_d + kp * (q_d - q_s) + kd * (qd_d - qd_s);
    Eigen::VectorXd tau = dynamics.torques(q_s, qd_s, command);
    bool saturated = false;
    for (int i = 0; i < n; ++i) {
      const double ratio = std::abs(tau[i]) / effort[i];
      if (ratio > r.peak_torque_ratio) {
        r.peak_torque_ratio = ratio;
        r.peak_joint = i;
      }
      if (ratio > 1.0) {
        tau[i] = std::copysign(effort[i], tau[i]);
        saturated = true;
      }
    }
    r.saturated_steps += saturated ? 1 : 0;
    r.t[k] = time;
    r.q_sim.row(k) = q_s.transpose();
    r.tau.row(k) = tau.transpose();
    forward_kinematics(model, q_s, ws);
    const Eigen::Vector3d executed = ws.end.translation();
    forward_kinematics(model, q_d, ws);
    r.executed.row(k) = executed.transpose();
    r.distance[k] = (executed - ws.end.translation()).norm();
    error_sum += r.distance[k];
    r.max_error = std::max(r.max_error, r.distance[k]);
    if (k + 1 == N) break;
    w.body->clearForcesAndTorques();
    for (int i = 0; i < n; ++i) w.body->addJointTorque(i, tau[i]);
    w.world->stepSimulation(h, 0, h);
  }
  r.mean_error = error_sum / N;
  return r;
}

std::string dynamics_csv(const RobotModel& model, const DynamicsReplay& r) {
  std::ostringstream out;
  out << "t";
  for (const Joint& j : model.joints()) out << ",q_sim_" << j.name;
  for (const Joint& j : model.joints()) out << ",tau_" << j.name;
  out << ",x,y,z,distance\n";
  char buffer[32];
  const auto num = [&](double v) {
    std::snprintf(buffer, sizeof buffer, "%.9g", v);
    return std::string(buffer);
  };
  for (Eigen::Index k = 0; k < r.t.size(); ++k) {
    out << num(r.t[k]);
    for (Eigen::Index i = 0; i < r.q_sim.cols(); ++i) out << "," << num(r.q_sim(k, i));
    for (Eigen::Index i = 0; i < r.tau.cols(); ++i) out << "," << num(r.tau(k, i));
    for (int c = 0; c < 3; ++c) out << "," << num(r.executed(k, c));
    out << "," << num(r.distance[k]) << "\n";
  }
  return out.str();
}

std::string replay_line(const RobotModel& model, const DynamicsReplay& r) {
  char line[256];
  std::snprintf(line, sizeof line,
                "dynamics: mean/max end-effector tracking error %.3g/%.3g m, peak torque/effort "
                "%.2f (%s), saturated steps %d of %d",
                r.mean_error, r.max_error, r.peak_torque_ratio,
                model.joints()[r.peak_joint].name.c_str(), r.saturated_steps,
                static_cast<int>(r.t.size()));
  return line;
}

}  // namespace isoemp
