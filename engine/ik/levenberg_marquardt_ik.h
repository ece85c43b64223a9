#pragma once

#include "common/random_stream.h"
#include "ik/ik_solver.h"
#include "kinematics/geometric_jacobian.h"
#include "kinematics/kinematics_workspace.h"

namespace isoemp {

// Levenberg-Marquardt on the weighted task error with joint limits by projection.
// Each iteration solves (J J^T + lambda I) y = e, steps dq = J^T y (joints resting on a
// limit that the step pushes outward are locked out of it), clamps q + dq to the
// limits and accepts the step only if the error dropped; lambda shrinks after an accepted
// step and grows after a rejected one, so the solver is Gauss-Newton near a solution and
// gradient descent far from it or near singularities. An attempt ends on convergence, on
// stall (accepted steps that barely improve ||e||^2, or lambda past 1e8), or at
// max_iterations, and keeps the best configuration: an unreachable target ends quickly with
// its smallest residual. Failed attempts are retried from random configurations when
// options.restarts > 0; attempts that still have a restart after them give up sooner.
class LevenbergMarquardtIk : public IkSolver {
 public:
  LevenbergMarquardtIk(const RobotModel& model, const IkOptions& options);
  using IkSolver::solve;
  void solve(const Eigen::Isometry3d& target, const Eigen::Ref<const Eigen::VectorXd>& seed,
             IkResult& result) override;
  std::unique_ptr<IkSolver> clone() const override;
  void reseed(std::uint64_t seed) override { rng_.seed(seed); }
  const KinematicsWorkspace* result_kinematics() const override {
    return ws_is_result_ ? &ws_ : nullptr;
  }

 private:
  // One attempt from q_; leaves the best configuration in q_, returns ||e||^2.
  template <int M>
  double attempt(const Eigen::Isometry3d& target, bool last, int& iterations);

  KinematicsWorkspace ws_;
  KinematicsWorkspace ws_try_;
  Jacobian J_;
  Eigen::VectorXd q_, q_try_, dq_, best_q_;
  Eigen::Isometry3d best_end_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd ws_q_;  // the configuration ws_ was computed for
  bool ws_valid_ = false;
  bool ws_is_result_ = false;  // ws_q_ is the last result's q (the best attempt was the last)
  RandomStream rng_;           // restarts; reseeded per roll-out, so its seeding must be cheap
};

}  // namespace isoemp
