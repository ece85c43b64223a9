#pragma once

#include <algorithm>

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
//
// Paths (a solve whose seed is the last answer, since start_path()) carry two things on from
// step to step:
// - The curvature, in position mode, when the last two answers converged and the last was
//   reached from the one before: with q_{t-1} the seed, q_{t-2} the answer before and
//   Delta = q_{t-1} - q_{t-2}, the last step met the second-order term
//   (1/2) H[Delta, Delta] = p(q_{t-2}) - p(q_{t-1}) + J Delta of the position p(q). A smooth
//   path's next step meets about the same, so the first step aims at e minus it. Without it
//   a Gauss-Newton step from one sample to the next (1.5 cm on golf_lwr4) lands about 0.1 mm
//   off, and most steps need a second iteration. A rejected prediction is followed by the
//   plain step at the same damping.
// - The damping, when the last answer was far from its target (out of reach): the next
//   target is a little further along the same boundary, and starting again from 0.1 ||e||^2
//   only repeats the rejected steps that raised it. Not when the last answer gave up (its
//   damping passed the maximum): from there no step moves the arm at all.
class LevenbergMarquardtIk : public IkSolver {
 public:
  LevenbergMarquardtIk(const RobotModel& model, const IkOptions& options);
  LevenbergMarquardtIk(const LevenbergMarquardtIk&) = delete;  // ws_ points into itself
  LevenbergMarquardtIk& operator=(const LevenbergMarquardtIk&) = delete;
  using IkSolver::solve;
  void solve(const Eigen::Isometry3d& target, const Eigen::Ref<const Eigen::VectorXd>& seed,
             IkResult& result) override;
  std::unique_ptr<IkSolver> clone() const override;
  void start_path() override { path_ = PathState(); }
  void reseed(std::uint64_t seed) override { rng_.seed(seed); }
  const KinematicsWorkspace* result_kinematics() const override {
    return ws_is_result_ ? ws_ : nullptr;
  }

 private:
  // What the last solve leaves for the next step of a path.
  struct PathState {
    bool last_answer = false;  // a solve since start_path()
    bool last_converged = false;
    bool last_continued = false;  // and before_q_, before_p_ are the answer it continued from
    bool last_far = false;        // its residual was far above the tolerance
    double end_lambda = 0.0;      // the damping its last attempt ended with
  };

  // One attempt from q_; leaves the best configuration in q_, returns ||e||^2. ws_at_q: ws_
  // already holds q_'s kinematics. curved: the first step allows for the curvature between
  // before_q_ and q_ (M = 3 only); the damping starts at no less than lambda_floor.
  template <int M>
  double attempt(const Eigen::Isometry3d& target, bool ws_at_q, bool last, bool curved,
                 double lambda_floor, int& iterations);

  // The kinematics at q_ and at the trial step; an accepted step swaps the pointers.
  KinematicsWorkspace workspaces_[2];
  KinematicsWorkspace* ws_ = &workspaces_[0];
  KinematicsWorkspace* ws_try_ = &workspaces_[1];
  Jacobian J_;
  Eigen::VectorXd q_, q_try_, dq_, best_q_;
  // The joints' limits side by side (in Joint they lie hundreds of bytes apart): each
  // iteration reads them all.
  Eigen::VectorXd lower_, upper_;
  Eigen::Isometry3d best_end_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd ws_q_;  // the configuration ws_ was computed for
  bool ws_valid_ = false;
  bool ws_is_result_ = false;  // ws_q_ is the last result's q (the best attempt was the last)
  PathState path_;
  Eigen::VectorXd before_q_, seed_q_;  // seed_q_: the seed, until the solve ends
  Eigen::Vector3d before_p_ = Eigen::Vector3d::Zero();
  RandomStream rng_;  // restarts; reseeded per roll-out, so its seeding must be cheap
};

}  // namespace isoemp
