#include "dynamics/inverse_dynamics.h"

#include <Eigen/Geometry>

#include "common/error.h"

namespace isoemp {
namespace {

Eigen::Matrix3d skew_square(const Eigen::Vector3d& d) {
  // Parallel-axis term: |d|^2 E - d d^T.
  return d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose();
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
  const int n = static_cast<int>(joints_.size());
  // Per joint, in its child frame: R (child in parent), p (child origin in parent), the
  // angular velocity/acceleration w, dw, the origin's linear acceleration a.
  thread_local std::vector<Eigen::Matrix3d> R;
  thread_local std::vector<Eigen::Vector3d> p, w, dw, a, F, N;
  R.resize(n);
  p.resize(n);
  w.resize(n);
  dw.resize(n);
  a.resize(n);
  F.resize(n);
  N.resize(n);
  Eigen::Vector3d w_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d dw_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_prev = -gravity_;  // the base accelerates up: gravity for every body
  for (int i = 0; i < n; ++i) {
    const Joint& j = joints_[i];
    const Eigen::Vector3d& s = j.axis;
    if (j.is_revolute()) {
      R[i] = j.origin.linear() * Eigen::AngleAxisd(q[i], s).toRotationMatrix();
      p[i] = j.origin.translation();
    } else {
      R[i] = j.origin.linear();
      p[i] = j.origin.translation() + j.origin.linear() * (s * q[i]);
    }
    const Eigen::Matrix3d Rt = R[i].transpose();
    const Eigen::Vector3d a_origin =
        Rt * (a_prev + dw_prev.cross(p[i]) + w_prev.cross(w_prev.cross(p[i])));
    const Eigen::Vector3d w_in = Rt * w_prev;
    if (j.is_revolute()) {
      w[i] = w_in + s * qd[i];
      dw[i] = Rt * dw_prev + w_in.cross(s * qd[i]) + s * qdd[i];
      a[i] = a_origin;
    } else {
      w[i] = w_in;
      dw[i] = Rt * dw_prev;
      a[i] = a_origin + 2.0 * w[i].cross(s * qd[i]) + s * qdd[i];
    }
    const RigidBody& b = bodies_[i];
    const Eigen::Vector3d a_com = a[i] + dw[i].cross(b.com) + w[i].cross(w[i].cross(b.com));
    F[i] = b.mass * a_com;
    N[i] = b.inertia * dw[i] + w[i].cross(b.inertia * w[i]);
    w_prev = w[i];
    dw_prev = dw[i];
    a_prev = a[i];
  }
  Eigen::VectorXd tau(n);
  Eigen::Vector3d f = Eigen::Vector3d::Zero();  // wrench the child exerts, in frame i
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (int i = n - 1; i >= 0; --i) {
    Eigen::Vector3d f_child = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_child = Eigen::Vector3d::Zero();
    if (i + 1 < n) {
      f_child = R[i + 1] * f;
      m_child = R[i + 1] * m + p[i + 1].cross(f_child);
    }
    const RigidBody& b = bodies_[i];
    f = F[i] + f_child;
    m = N[i] + m_child + b.com.cross(F[i]);
    tau[i] = joints_[i].is_revolute() ? m.dot(joints_[i].axis) : f.dot(joints_[i].axis);
  }
  return tau;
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
