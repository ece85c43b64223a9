#pragma once

#include "ik/ik_solver.h"
#include "kinematics/geometric_jacobian.h"
#include "kinematics/kinematics_workspace.h"

namespace isoemp {

// The reference procedure of Maeda et al. 2016, Algorithm 1: for a fixed nIterMax
// (options.max_iterations) steps q <- q + alpha J^+ e, keeping the configuration of minimum
// error. J^+ is the Moore-Penrose pseudo-inverse (via SVD). Joint positions are clamped to
// the limits after every step so that the result is executable; there is no early stop
// other than reaching the tolerance, as in the paper.
class PaperAlgorithm1Ik : public IkSolver {
 public:
  PaperAlgorithm1Ik(const RobotModel& model, const IkOptions& options);
  using IkSolver::solve;
  void solve(const Eigen::Isometry3d& target, const Eigen::Ref<const Eigen::VectorXd>& seed,
             IkResult& result) override;
  std::unique_ptr<IkSolver> clone() const override;

 private:
  KinematicsWorkspace ws_;
  Jacobian J_;
  Eigen::VectorXd q_, best_q_;
};

}  // namespace isoemp
