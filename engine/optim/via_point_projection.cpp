#include "optim/via_point_projection.h"

#include <Eigen/QR>

#include "cost/via_point_outcome.h"

namespace isoemp {

ViaPointProjection::ViaPointProjection(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& metric,
                                       const std::vector<ViaPoint>& via_points, double dt) {
  const int V = static_cast<int>(via_points.size());
  if (V == 0) return;
  const int T = static_cast<int>(Phi.rows());
  Phi_v_.resize(V, Phi.cols());
  points_.resize(V, 3);
  for (int v = 0; v < V; ++v) {
    Phi_v_.row(v) = Phi.row(via_point_step(via_points[v].time, dt, T));
    points_.row(v) = via_points[v].position.transpose();
  }
  const Eigen::MatrixXd S_Phi = metric * Phi_v_.transpose();  // N x V
  const Eigen::MatrixXd gram = Phi_v_ * S_Phi;                // V x V
  gain_ = S_Phi * gram.completeOrthogonalDecomposition().pseudoInverse();
}

void ViaPointProjection::apply(const Eigen::Isometry3d& T_WD, Eigen::MatrixXd& theta_S) const {
  if (empty()) return;
  thread_local Eigen::MatrixXd residual;  // V x 3, this thread's
  residual.resize(points_.rows(), 3);
  for (Eigen::Index v = 0; v < points_.rows(); ++v) {
    // Into a fixed-size vector first: a dynamic row in the product would take a heap temporary.
    const Eigen::Vector3d point = points_.row(v).transpose();
    const Eigen::Vector3d in_D = T_WD.linear().transpose() * (point - T_WD.translation());
    residual.row(v) = in_D.transpose();
  }
  residual.noalias() -= Phi_v_.lazyProduct(theta_S);  // lazy: no product workspace
  theta_S.noalias() += gain_.lazyProduct(residual);
}

}  // namespace isoemp
