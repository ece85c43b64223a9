#include "timing/joint_path_spline.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace isoemp {
namespace {

// Samples this close to the first (last) one, in every joint, count as resting there.
constexpr double kRestTolerance = 1e-12;

bool same_configuration(const Eigen::MatrixXd& q, int a, int b) {
  return ((q.row(a) - q.row(b)).cwiseAbs().array() <= kRestTolerance).all();
}

}  // namespace

JointPathSpline::JointPathSpline(const Eigen::MatrixXd& q, double h) : q_(q), h_(h) {
  assert(q.rows() >= 1 && h > 0.0);
  const int T = samples();
  m_ = Eigen::MatrixXd::Zero(T, dof());
  begin_ = 0;
  while (begin_ + 1 < T && same_configuration(q_, begin_ + 1, 0)) ++begin_;
  end_ = T - 1;
  while (end_ - 1 > begin_ && same_configuration(q_, end_ - 1, T - 1)) --end_;
  if (end_ <= begin_) {
    end_ = begin_;
    return;
  }
  // Clamped spline on [begin_, end_] with the end slopes of the first and last step: the
  // tridiagonal system for the second derivatives, 2 m_b + m_b+1 = 6 ((q_b+1 - q_b) / h -
  // q'_b) / h = 0 at the ends, m_i-1 + 4 m_i + m_i+1 = 6 (q_i+1 - 2 q_i + q_i-1) / h^2 inside;
  // one Thomas factorization for every joint.
  const int n = end_ - begin_ + 1;
  Eigen::VectorXd diagonal(n), c_prime(n);
  Eigen::MatrixXd rhs(n, dof());
  const double k = 6.0 / (h_ * h_);
  for (int i = 0; i < n; ++i) {
    const int g = begin_ + i;
    if (i == 0 || i == n - 1) {
      rhs.row(i).setZero();  // the slope there is the step's own
    } else {
      rhs.row(i) = k * (q_.row(g + 1) - 2.0 * q_.row(g) + q_.row(g - 1));
    }
    diagonal[i] = (i == 0 || i == n - 1) ? 2.0 : 4.0;
  }
  // Forward sweep (sub- and super-diagonal are 1).
  c_prime[0] = 1.0 / diagonal[0];
  rhs.row(0) /= diagonal[0];
  for (int i = 1; i < n; ++i) {
    const double d = diagonal[i] - c_prime[i - 1];
    c_prime[i] = 1.0 / d;
    rhs.row(i) = (rhs.row(i) - rhs.row(i - 1)) / d;
  }
  for (int i = n - 2; i >= 0; --i) rhs.row(i) -= c_prime[i] * rhs.row(i + 1);
  m_.middleRows(begin_, n) = rhs;
}

void JointPathSpline::evaluate(double s, Eigen::Ref<Eigen::VectorXd> q,
                               Eigen::Ref<Eigen::VectorXd> dq,
                               Eigen::Ref<Eigen::VectorXd> ddq) const {
  const double b = motion_begin(), e = motion_end();
  if (!moves() || s < b || s > e) {
    q = (s < b || !moves()) ? q_.row(begin_).transpose() : q_.row(end_).transpose();
    dq.setZero();
    ddq.setZero();
    return;
  }
  const int k = std::min(static_cast<int>(std::floor(s / h_)), end_ - 1);
  const double t = s / h_ - k;
  const double A = 1.0 - t, B = t;
  const double h2 = h_ * h_ / 6.0;
  for (int j = 0; j < dof(); ++j) {
    const double q0 = q_(k, j), q1 = q_(k + 1, j), m0 = m_(k, j), m1 = m_(k + 1, j);
    q[j] = A * q0 + B * q1 + ((A * A * A - A) * m0 + (B * B * B - B) * m1) * h2;
    dq[j] =
        (q1 - q0) / h_ - (3.0 * A * A - 1.0) * h_ / 6.0 * m0 + (3.0 * B * B - 1.0) * h_ / 6.0 * m1;
    ddq[j] = A * m0 + B * m1;
  }
}

void JointPathSpline::third_derivative(double s, Eigen::Ref<Eigen::VectorXd> dddq) const {
  if (!moves() || s < motion_begin() || s > motion_end()) {
    dddq.setZero();
    return;
  }
  const int k = std::min(static_cast<int>(std::floor(s / h_)), end_ - 1);
  dddq = (m_.row(k + 1) - m_.row(k)).transpose() / h_;
}

Eigen::VectorXd JointPathSpline::position(double s) const {
  Eigen::VectorXd q(dof()), dq(dof()), ddq(dof());
  evaluate(s, q, dq, ddq);
  return q;
}

}  // namespace isoemp
