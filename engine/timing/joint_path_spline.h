#pragma once

#include <Eigen/Core>

namespace isoemp {

// The joint path q(s) through T samples q_k at s_k = k h, s the time on the demonstration's
// clock [s] (so ds/dt = 1 is the demonstrated pace): a C2 cubic spline, clamped to the
// samples' own slope (one-sided differences) where the motion begins and ends, so that a
// straight run of samples is a straight line. Samples equal to the first (last) one are a
// rest before (after) the motion: q stays exactly there, with zero derivatives.
class JointPathSpline {
 public:
  // q: T x dof (T >= 1), h > 0 the sample step.
  JointPathSpline(const Eigen::MatrixXd& q, double h);

  int dof() const { return static_cast<int>(q_.cols()); }
  int samples() const { return static_cast<int>(q_.rows()); }
  double step() const { return h_; }
  double length() const { return h_ * (samples() - 1); }  // S [s]
  // Where the motion begins and ends [s]; equal when the path never moves.
  double motion_begin() const { return h_ * begin_; }
  double motion_end() const { return h_ * end_; }
  bool moves() const { return end_ > begin_; }
  // dq/ds where the motion begins and ends (the clamped slopes).
  Eigen::VectorXd begin_slope() const {
    return (q_.row(begin_ + 1) - q_.row(begin_)).transpose() / h_;
  }
  Eigen::VectorXd end_slope() const { return (q_.row(end_) - q_.row(end_ - 1)).transpose() / h_; }

  // q, dq/ds and d2q/ds2 at s, clamped to [0, S]; the outputs must have dof() entries.
  void evaluate(double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                Eigen::Ref<Eigen::VectorXd> ddq) const;
  Eigen::VectorXd position(double s) const;
  // d3q/ds3 at s: constant on each piece (the piece s falls in; zero outside the motion).
  void third_derivative(double s, Eigen::Ref<Eigen::VectorXd> dddq) const;

 private:
  Eigen::MatrixXd q_;  // the samples
  Eigen::MatrixXd m_;  // d2q/ds2 at the knots (zero outside the motion)
  double h_;
  int begin_ = 0, end_ = 0;  // sample indices of the motion's ends
};

}  // namespace isoemp
