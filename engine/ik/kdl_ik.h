#pragma once

#include <memory>

#include "ik/ik_solver.h"

namespace isoemp {

// orocos-kdl's position IK solvers over the same chain (built from the RobotModel, tool
// included): the peer our solver is measured against. NR_JL: Newton-Raphson with the
// pseudo-inverse velocity solver and joint limits, pose mode only (its stop test is on the
// full twist). LMA: KDL's Levenberg-Marquardt, no joint limits (results are clamped and
// reported as reached); position mode through its task weights (1,1,1,0,0,0).
class KdlIk : public IkSolver {
 public:
  enum class Variant { kNrJl, kLma };
  KdlIk(const RobotModel& model, const IkOptions& options, Variant variant);
  ~KdlIk() override;
  using IkSolver::solve;
  void solve(const Eigen::Isometry3d& target, const Eigen::Ref<const Eigen::VectorXd>& seed,
             IkResult& result) override;
  std::unique_ptr<IkSolver> clone() const override;

 private:
  struct Impl;
  Variant variant_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isoemp
