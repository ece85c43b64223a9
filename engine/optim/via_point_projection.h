#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "cost/via_point.h"

namespace isoemp {

// The shape conditioned on the position via-points, as ProMPs condition on a via-point
// (Paraschos, Daniel, Peters, Neumann, NIPS 2013). X_W(t) = R (Phi theta_S)(t) + p, so for a
// given T_WD = (R, p) the via-points are the linear equalities Phi_v theta_S = (P_v - 1 p^T) R
// (Phi_v the basis rows at the via steps, P_v the points, one row each). apply() moves
// theta_S onto them by the smallest step in the metric of the exploration's own shape
// covariance Sigma:
//   theta_S += Sigma Phi_v^T (Phi_v Sigma Phi_v^T)^+ ((P_v - 1 p^T) R - Phi_v theta_S),
// so the adapted trajectory passes every via-point by construction and bends there as the
// noise would bend it. Via-points that contradict each other (two points at one step) get
// the least-squares compromise (the pseudo-inverse).
class ViaPointProjection {
 public:
  ViaPointProjection() = default;  // none: apply() leaves theta_S as it is
  // Phi: T x N; metric: N x N, positive definite (ExplorationNoise::shape_covariance());
  // via-points with their times on the clock of step dt.
  ViaPointProjection(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& metric,
                     const std::vector<ViaPoint>& via_points, double dt);

  bool empty() const { return gain_.size() == 0; }
  // theta_S (N x 3) onto the via-points under T_WD. Allocation-free after a thread's first call.
  void apply(const Eigen::Isometry3d& T_WD, Eigen::MatrixXd& theta_S) const;

 private:
  Eigen::MatrixXd Phi_v_;   // V x N
  Eigen::MatrixXd gain_;    // N x V: Sigma Phi_v^T (Phi_v Sigma Phi_v^T)^+
  Eigen::MatrixXd points_;  // V x 3, in W
};

}  // namespace isoemp
