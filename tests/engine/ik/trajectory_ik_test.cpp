#include "ik/trajectory_ik.h"

#include <cmath>

#include <gtest/gtest.h>

#include "ik/levenberg_marquardt_ik.h"
#include "kinematics/forward_kinematics.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

// A smooth Cartesian circle in front of the robot, 360 steps (3 s at 120 Hz).
std::vector<Eigen::Isometry3d> circle(const Eigen::Vector3d& centre, double radius, int T) {
  std::vector<Eigen::Isometry3d> path(T, Eigen::Isometry3d::Identity());
  for (int t = 0; t < T; ++t) {
    const double a = 2 * M_PI * t / (T - 1);
    path[t].translation() = centre + radius * Eigen::Vector3d(0, std::cos(a), std::sin(a));
  }
  return path;
}

TEST(TrackTrajectory, WarmStartedSmoothPathSucceedsAtEveryStep) {
  for (const char* robot : {"lwr4", "irb140"}) {
    const RobotModel model =
        RobotModel::from_urdf_file(test::asset(std::string("robots/") + robot + ".urdf"));
    IkOptions options;
    LevenbergMarquardtIk ik(model, options);
    const auto path = circle(Eigen::Vector3d(0.5, 0.0, 0.6), 0.15, 360);
    // Start from a solution of the first point.
    IkOptions first_options = options;
    first_options.restarts = 20;
    LevenbergMarquardtIk first(model, first_options);
    const IkResult start = first.solve(path[0], Eigen::VectorXd::Constant(model.dof(), 0.3));
    ASSERT_TRUE(start.converged);
    const TrajectoryIkResult result = track_trajectory(ik, path, start.q);
    EXPECT_EQ(result.converged_steps, 360) << robot;
    EXPECT_LT(result.e.maxCoeff(), 1e-6) << robot;
    // Warm starts keep the joint path continuous.
    for (int t = 1; t < 360; ++t) {
      EXPECT_LT((result.q.row(t) - result.q.row(t - 1)).norm(), 0.1) << robot << " step " << t;
    }
  }
}

// The extrapolated seed needs fewer iterations on a smooth path, and its projection keeps a
// redundant arm from drifting: the joint path stays as close to the plain warm start's.
TEST(TrackTrajectory, ExtrapolatedSeedsSaveIterationsWithoutDrift) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/lwr4.urdf"));
  IkOptions options;
  options.tolerance = 1e-4;
  LevenbergMarquardtIk ik(model, options);
  const auto path = circle(Eigen::Vector3d(0.5, 0.0, 0.6), 0.15, 360);
  IkOptions first_options = options;
  first_options.restarts = 20;
  LevenbergMarquardtIk first(model, first_options);
  const IkResult start = first.solve(path[0], Eigen::VectorXd::Constant(model.dof(), 0.3));
  ASSERT_TRUE(start.converged);
  TrajectoryIkResult plain, extrapolated;
  IkResult step;
  track_trajectory(ik, path, start.q, plain, step);
  TrackingOptions tracking;
  tracking.extrapolate = true;
  tracking.keep_frames = true;
  track_trajectory(ik, path, start.q, extrapolated, step, tracking);
  EXPECT_EQ(extrapolated.converged_steps, 360);
  EXPECT_LT(extrapolated.iterations, plain.iterations);
  EXPECT_LT((extrapolated.q - plain.q).rowwise().norm().maxCoeff(), 0.05);
  // The kept frames are the kinematics of each step's answer.
  ASSERT_EQ(extrapolated.joint_frames.size(), 360u * model.dof());
  KinematicsWorkspace ws(model);
  for (int t : {0, 100, 359}) {
    forward_kinematics(model, extrapolated.q.row(t).transpose(), ws);
    for (int i = 0; i < model.dof(); ++i) {
      EXPECT_TRUE(
          extrapolated.joint_frames[t * model.dof() + i].isApprox(ws.joint_frames[i], 1e-12))
          << "step " << t << " joint " << i;
    }
  }
}

TEST(TrackTrajectory, UnreachableStepsKeepTheirBestResidualAndNeverNaN) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/planar3r.urdf"));
  IkOptions options;
  LevenbergMarquardtIk ik(model, options);
  // A line that leaves the 1.2 m reach and comes back.
  std::vector<Eigen::Isometry3d> path(100, Eigen::Isometry3d::Identity());
  for (int t = 0; t < 100; ++t) {
    path[t].translation() = Eigen::Vector3d(0.6 + 1.0 * std::sin(M_PI * t / 99), 0.3, 0.0);
  }
  const TrajectoryIkResult result = track_trajectory(ik, path, Eigen::Vector3d(0.3, 0.3, 0.3));
  ASSERT_EQ(result.e.size(), 100);
  EXPECT_TRUE(result.e.allFinite());
  EXPECT_TRUE(result.q.allFinite());
  for (int t = 0; t < 100; ++t) {
    const double dist = path[t].translation().norm();
    if (dist > 1.2 + 1e-6) {
      EXPECT_NEAR(result.e[t], dist - 1.2, 2e-3) << "step " << t;  // stretched towards it
    } else if (dist < 1.15) {
      EXPECT_LT(result.e[t], 1e-6) << "step " << t;
    }
  }
  EXPECT_LT(result.converged_steps, 100);
}

}  // namespace
}  // namespace isoemp
