#pragma once

#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "cost/cost_model.h"
#include "ik/ik_options.h"
#include "kinematics/robot_model.h"
#include "optim/exploration_noise.h"
#include "optim/via_point_projection.h"
#include "policy/gaussian_basis.h"
#include "policy/policy_parameters.h"
#include "timing/retiming.h"

namespace isoemp {

enum class UpdaterMethod { kReps, kPi2, kCmaes };
// What the search hands back: its best clean roll-out, or (the paper's Algorithm 2 verbatim)
// the last one.
enum class Delivery { kBest, kLast };
// The exploration covariance: the scene's (decayed), or adapted by weighted maximum
// likelihood on top of it (REPS, PI^2; CMA-ES always adapts its own).
enum class CovarianceUpdate { kFixed, kAdapted };
// How the search treats the via-points' positions: as equalities every roll-out's shape is
// conditioned on (ViaPointProjection; the v3 term then charges only what the projection
// leaves: orientation, speed), or as the v3 cost alone (the paper's).
enum class ViaPointHandling { kConstrain, kCost };

// How the search runs: the updater and its settings, roll-outs and updates, the seed, what it
// delivers and when it stops.
struct OptimizerSettings {
  UpdaterMethod method = UpdaterMethod::kReps;  // the paper's; see docs/search.md
  double epsilon = 0.5;                         // REPS KL bound
  double h = 10.0;                              // PI^2 eliteness
  int rollouts = 30;                            // noisy roll-outs per update
  int updates = 100;                            // K
  std::uint64_t seed = 1;
  double min_total_cost = 0.0;  // success: a clean roll-out below this ends the search
  Delivery deliver = Delivery::kBest;
  // Every exploration std-dev is multiplied by `decay` per update, down to
  // `min_sigma_fraction` of the scene's (REPS, PI^2; CMA-ES has its own step-size control).
  double decay = 1.0;
  double min_sigma_fraction = 0.05;
  CovarianceUpdate covariance = CovarianceUpdate::kFixed;
  double covariance_rate = 0.5;  // weight of the new estimate in the adapted covariance
  // Convergence: the search ends when its best clean cost has improved by less than this
  // fraction over the last `patience` updates (0: never).
  double tolerance = 0.0;
  int patience = 20;
  ViaPointHandling via_points = ViaPointHandling::kConstrain;
};

// Every input of one ISOEMP search, immutable while it runs.
struct Problem {
  Problem(std::shared_ptr<const RobotModel> robot, Eigen::MatrixXd demonstration, double step,
          GaussianBasis shape_basis, CostModel cost_model)
      : model(std::move(robot)),
        X_H(std::move(demonstration)),
        dt(step),
        basis(std::move(shape_basis)),
        cost(std::move(cost_model)) {}

  std::shared_ptr<const RobotModel> model;
  Eigen::MatrixXd X_H;  // T x 3, the demonstration in D
  double dt;            // sample step [s]
  GaussianBasis basis;
  CostModel cost;
  PolicyParameters theta0;  // the initial guess: theta_L0 and theta_S0 = fit(X_H)
  ExplorationSettings exploration;
  IkMethod ik_method = IkMethod::kLevenbergMarquardt;
  IkOptions ik;                  // tracking: warm starts, no restarts
  int first_step_restarts = 20;  // the first step starts from q0 and may restart
  Eigen::VectorXd q0;            // the robot's configuration before the motion
  Eigen::Matrix3d orientation_D = Eigen::Matrix3d::Identity();  // pose mode: end frame in D
  OptimizerSettings optimizer;
  TimingSettings timing;  // how the delivered path is timed (timing/retiming.h)
  // Under ViaPointHandling::kConstrain with a shape that may move: the via-points' projection,
  // applied to every roll-out's theta_S (empty otherwise).
  ViaPointProjection via_projection;
};

}  // namespace isoemp
