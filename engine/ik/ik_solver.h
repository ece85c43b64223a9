#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ik/ik_options.h"
#include "ik/ik_result.h"
#include "kinematics/kinematics_workspace.h"
#include "kinematics/robot_model.h"

namespace isoemp {

// One inverse kinematics solver with its own scratch space: not shareable between threads,
// clone() one per thread. The model must outlive the solver.
class IkSolver {
 public:
  IkSolver(const RobotModel& model, const IkOptions& options) : model_(model), options_(options) {}
  virtual ~IkSolver() = default;

  // Solves for the end frame reaching `target` (base frame; only its translation in position
  // mode) starting from `seed`. Writes into `result`, reusing its storage; `seed` may be
  // result.q itself (solvers read it before they write).
  virtual void solve(const Eigen::Isometry3d& target, const Eigen::Ref<const Eigen::VectorXd>& seed,
                     IkResult& result) = 0;
  virtual std::unique_ptr<IkSolver> clone() const = 0;
  // Restarts the stream of random restart configurations (solvers without restarts ignore
  // it), so that a caller can make results independent of the solver's history.
  virtual void reseed(std::uint64_t /*seed*/) {}
  // The next solve begins a path: solvers that carry something from one step of a path to
  // the next (LevenbergMarquardtIk: the curvature and the damping) forget the last solves,
  // so that a path's answers do not depend on what the solver did before.
  virtual void start_path() {}
  // The kinematics at the last solve's result.q when the solver still holds them (so that a
  // caller needing the links' frames saves a forward kinematics pass), else nullptr.
  virtual const KinematicsWorkspace* result_kinematics() const { return nullptr; }

  IkResult solve(const Eigen::Isometry3d& target, const Eigen::Ref<const Eigen::VectorXd>& seed) {
    IkResult result;
    solve(target, seed, result);
    return result;
  }
  const RobotModel& model() const { return model_; }
  const IkOptions& options() const { return options_; }

 protected:
  const RobotModel& model_;
  IkOptions options_;
};

// Throws Error for a combination a method cannot do (e.g. KDL NR_JL in position mode).
// Names as users type them: "lm", "paper", "kdl-nrjl", "kdl-lma". Throws Error naming
// `where` for an unknown name.
IkMethod ik_method_from_name(const std::string& name, const std::string& where);
// The name users type for `method` (the inverse of ik_method_from_name).
std::string ik_method_name(IkMethod method);

// A solver of `method` for the model's chain.
std::unique_ptr<IkSolver> make_ik_solver(IkMethod method, const RobotModel& model,
                                         const IkOptions& options);

}  // namespace isoemp
