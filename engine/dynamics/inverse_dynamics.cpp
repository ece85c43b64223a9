#include "dynamics/inverse_dynamics.h"

#include <Eigen/Geometry>

#include "common/error.h"

namespace isoemp {
namespace {

Eigen::Matrix3d skew_square(const Eigen::Vector3d& d) {
  // Parallel-axis term: |d|^2 E - d d^T.
  return d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose();
}

// Per joint, in its child frame: R (child in parent) and p (child origin in parent), placed
// once per q; and a pass's w, dw, a (newton_euler) and the body's force and moment F, N.
struct ChainFrames {
  std::vector<Eigen::Matrix3d> R;
  std::vector<Eigen::Vector3d> p, w, dw, a, F, N;
};

void place_frames(const std::vector<Joint>& joints, const Eigen::VectorXd& q, ChainFrames& f) {
  const int n = static_cast<int>(joints.size());
  for (auto* v : {&f.p, &f.w, &f.dw, &f.a, &f.F, &f.N}) v->resize(n);
  f.R.resize(n);
  for (int i = 0; i < n; ++i) {
    const Joint& j = joints[i];
    if (j.is_revolute()) {
      f.R[i] = j.origin.linear() * Eigen::AngleAxisd(q[i], j.axis).toRotationMatrix();
      f.p[i] = j.origin.translation();
    } else {
      f.R[i] = j.origin.linear();
      f.p[i] = j.origin.translation() + j.origin.linear() * (j.axis * q[i]);
    }
  }
}

// One Newton-Euler pass over placed frames: the angular velocity/acceleration w, dw and the
// origin's linear acceleration a outwards from the base (which accelerates by a_base), then
// the wrenches inwards.
template <class Out>
void newton_euler(const std::vector<Joint>& joints, const std::vector<RigidBody>& bodies,
                  const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                  const Eigen::Vector3d& a_base, ChainFrames& f, Out&& tau) {
  const int n = static_cast<int>(joints.size());
  Eigen::Vector3d w_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d dw_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_prev = a_base;
  for (int i = 0; i < n; ++i) {
    const Joint& j = joints[i];
    const Eigen::Vector3d& s = j.axis;
    const Eigen::Matrix3d Rt = f.R[i].transpose();
    const Eigen::Vector3d a_origin =
        Rt * (a_prev + dw_prev.cross(f.p[i]) + w_prev.cross(w_prev.cross(f.p[i])));
    const Eigen::Vector3d w_in = Rt * w_prev;
    if (j.is_revolute()) {
      f.w[i] = w_in + s * qd[i];
      f.dw[i] = Rt * dw_prev + w_in.cross(s * qd[i]) + s * qdd[i];
      f.a[i] = a_origin;
    } else {
      f.w[i] = w_in;
      f.dw[i] = Rt * dw_prev;
      f.a[i] = a_origin + 2.0 * f.w[i].cross(s * qd[i]) + s * qdd[i];
    }
    const RigidBody& b = bodies[i];
    const Eigen::Vector3d a_com = f.a[i] + f.dw[i].cross(b.com) + f.w[i].cross(f.w[i].cross(b.com));
    f.F[i] = b.mass * a_com;
    f.N[i] = b.inertia * f.dw[i] + f.w[i].cross(b.inertia * f.w[i]);
    w_prev = f.w[i];
    dw_prev = f.dw[i];
    a_prev = f.a[i];
  }
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // wrench the child exerts, in frame i
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int i = n - 1; i >= 0; --i) {
    Eigen::Vector3d f_child = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_child = Eigen::Vector3d::Zero();
    if (i + 1 < n) {
      f_child = f.R[i + 1] * force;
      m_child = f.R[i + 1] * moment + f.p[i + 1].cross(f_child);
    }
    const RigidBody& b = bodies[i];
    force = f.F[i] + f_child;
    moment = f.N[i] + m_child + b.com.cross(f.F[i]);
    tau[i] = joints[i].is_revolute() ? moment.dot(joints[i].axis) : force.dot(joints[i].axis);
  }
}

}  // namespace

InverseDynamics::InverseDynamics(const RobotModel& model, const Eigen::Vector3d& gravity)
    : joints_(model.joints()), bodies_(model.dof()), gravity_(gravity) {
  for (int i = 0; i < model.dof(); ++i) {
    RigidBody& body = bodies_[i];
    bool any = false;
    for (const ChainLink& link : model.links()) {
      if (link.joint != i || !link.has_inertial) continue;
      any = true;
      const Eigen::Vector3d c = link.offset * link.com;
      const Eigen::Matrix3d I =
          link.offset.linear() * link.inertia * link.offset.linear().transpose();
      const double m = body.mass + link.mass;
      const Eigen::Vector3d com = m > 0.0 ? (body.mass * body.com + link.mass * c) / m : c;
      body.inertia = body.inertia + body.mass * skew_square(body.com - com) + I +
                     link.mass * skew_square(c - com);
      body.com = com;
      body.mass = m;
    }
    if (!any) {
      throw Error(model.source() + ": joint '" + model.joints()[i].name +
                  "' moves no link with an <inertial>; dynamics need the URDF's masses");
    }
  }
}

Eigen::VectorXd InverseDynamics::torques(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                         const Eigen::VectorXd& qdd) const {
  thread_local ChainFrames frames;
  place_frames(joints_, q, frames);
  Eigen::VectorXd tau(joints_.size());
  // The base accelerates up: gravity for every body.
  newton_euler(joints_, bodies_, qd, qdd, -gravity_, frames, tau);
  return tau;
}

void InverseDynamics::path_torques(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                   const Eigen::VectorXd& ddq, Eigen::Ref<Eigen::VectorXd> m,
                                   Eigen::Ref<Eigen::VectorXd> c,
                                   Eigen::Ref<Eigen::VectorXd> g) const {
  thread_local ChainFrames frames;
  thread_local Eigen::VectorXd zero;
  place_frames(joints_, q, frames);
  zero.setZero(q.size());
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  newton_euler(joints_, bodies_, zero, zero, -gravity_, frames, g);
  newton_euler(joints_, bodies_, zero, dq, none, frames, m);
  newton_euler(joints_, bodies_, dq, ddq, none, frames, c);
}

Eigen::MatrixXd InverseDynamics::torques(const Eigen::MatrixXd& q, const Eigen::MatrixXd& qd,
                                         const Eigen::MatrixXd& qdd) const {
  Eigen::MatrixXd tau(q.rows(), q.cols());
  Eigen::VectorXd q_t(q.cols()), qd_t(q.cols()), qdd_t(q.cols());
  for (Eigen::Index t = 0; t < q.rows(); ++t) {
    q_t = q.row(t).transpose();
    qd_t = qd.row(t).transpose();
    qdd_t = qdd.row(t).transpose();
    tau.row(t) = torques(q_t, qd_t, qdd_t).transpose();
  }
  return tau;
}

}  // namespace isoemp
