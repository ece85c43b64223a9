#include "ik/paper_algorithm1_ik.h"

#include <limits>

#include <Eigen/SVD>

#include "ik/ik_result_fill.h"
#include "ik/pose_error.h"
#include "kinematics/forward_kinematics.h"

namespace isoemp {

PaperAlgorithm1Ik::PaperAlgorithm1Ik(const RobotModel& model, const IkOptions& options)
    : IkSolver(model, options),
      ws_(model),
      J_(6, model.dof()),
      q_(model.dof()),
      best_q_(model.dof()) {}

std::unique_ptr<IkSolver> PaperAlgorithm1Ik::clone() const {
  return std::make_unique<PaperAlgorithm1Ik>(model_, options_);
}

void PaperAlgorithm1Ik::solve(const Eigen::Isometry3d& target,
                              const Eigen::Ref<const Eigen::VectorXd>& seed, IkResult& result) {
  const bool pose = options_.mode == IkMode::kPose;
  const int m = pose ? 6 : 3;
  const double w = options_.orientation_weight;
  q_ = seed;
  model_.clamp(q_);
  double best = std::numeric_limits<double>::infinity();
  int iterations = 0;
  Eigen::VectorXd e(m);
  for (int it = 0; it <= options_.max_iterations; ++it) {
    forward_kinematics(model_, q_, ws_);
    if (pose) {
      e = weighted_pose_error<6>(target, ws_.end, w);
    } else {
      e = weighted_pose_error<3>(target, ws_.end, w);
    }
    const double err = e.norm();
    if (err < best) {
      best = err;
      best_q_ = q_;
    }
    if (err < options_.tolerance || it == options_.max_iterations) break;
    ++iterations;
    geometric_jacobian(model_, ws_, J_);
    if (pose) J_.bottomRows<3>() *= w;
    const Eigen::MatrixXd Jm = J_.topRows(m);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jm, Eigen::ComputeThinU | Eigen::ComputeThinV);
    q_ += options_.alpha * svd.solve(e);  // SVD least-squares solve = J^+ e
    model_.clamp(q_);
  }
  fill_ik_result(model_, options_, target, best_q_, ws_, result);
  result.iterations = iterations;
  result.restarts = 0;
}

}  // namespace isoemp
