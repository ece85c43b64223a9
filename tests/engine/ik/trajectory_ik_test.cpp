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

// The same path solved step by step by solvers without a history (each step plain
// Levenberg-Marquardt from the last answer), with the total iteration count.
TrajectoryIkResult track_without_history(const RobotModel& model, const IkOptions& options,
                                         const std::vector<Eigen::Isometry3d>& path,
                                         const Eigen::VectorXd& q0) {
  TrajectoryIkResult result;
  result.q.resize(static_cast<int>(path.size()), model.dof());
  Eigen::VectorXd q = q0;
  for (size_t t = 0; t < path.size(); ++t) {
    LevenbergMarquardtIk fresh(model, options);
    const IkResult step = fresh.solve(path[t], q);
    q = step.q;
    result.q.row(static_cast<int>(t)) = q.transpose();
    result.iterations += step.iterations;
    result.converged_steps += step.converged ? 1 : 0;
  }
  return result;
}

// Tracking allows for the path's curvature in each step's first iteration: on a smooth path
// nearly every step converges in one iteration (a plain Gauss-Newton step from the last
// answer lands just outside the 0.1 mm tolerance on about half of them), and the joint path
// stays the plain one's. The kept frames are the kinematics of each step's answer.
TEST(TrackTrajectory, CurvatureLetsASmoothPathConvergeInOneIterationPerStep) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/lwr4.urdf"));
  IkOptions options;
  options.tolerance = 1e-4;
  LevenbergMarquardtIk ik(model, options);
  constexpr int T = 60;  // 1.6 cm a step, as golf_lwr4's swing
  const auto path = circle(Eigen::Vector3d(0.5, 0.0, 0.6), 0.15, T);
  IkOptions first_options = options;
  first_options.restarts = 20;
  LevenbergMarquardtIk first(model, first_options);
  const IkResult start = first.solve(path[0], Eigen::VectorXd::Constant(model.dof(), 0.3));
  ASSERT_TRUE(start.converged);
  const TrajectoryIkResult plain = track_without_history(model, options, path, start.q);
  TrajectoryIkResult curved;
  IkResult step;
  TrackingOptions tracking;
  tracking.keep_frames = true;
  track_trajectory(ik, path, start.q, curved, step, tracking);
  EXPECT_EQ(plain.converged_steps, T);
  EXPECT_EQ(curved.converged_steps, T);
  EXPECT_LE(curved.iterations, T + 3);
  EXPECT_GE(plain.iterations, 3 * T / 2);
  EXPECT_LT((curved.q - plain.q).rowwise().norm().maxCoeff(), 0.01);
  ASSERT_EQ(curved.joint_frames.size(), static_cast<size_t>(T * model.dof()));
  KinematicsWorkspace ws(model);
  for (int t : {0, T / 2, T - 1}) {
    forward_kinematics(model, curved.q.row(t).transpose(), ws);
    for (int i = 0; i < model.dof(); ++i) {
      EXPECT_TRUE(curved.joint_frames[t * model.dof() + i].isApprox(ws.joint_frames[i], 1e-12))
          << "step " << t << " joint " << i;
    }
  }
}

// Where the path turns back, the prediction is wrong for a step: the plain step follows and
// every step still converges, in no more iterations than without the prediction.
TEST(TrackTrajectory, CurvaturePredictionRecoversWhereThePathTurnsBack) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/lwr4.urdf"));
  IkOptions options;
  options.tolerance = 1e-4;
  std::vector<Eigen::Isometry3d> path(90, Eigen::Isometry3d::Identity());
  for (int t = 0; t < 90; ++t) {
    const double s = (t % 30) / 29.0;  // three strokes, each back to where it began
    const double u = (t / 30) % 2 == 0 ? s : 1.0 - s;
    path[t].translation() = Eigen::Vector3d(0.5, -0.2 + 0.4 * u, 0.6 + 0.1 * std::sin(M_PI * u));
  }
  IkOptions first_options = options;
  first_options.restarts = 20;
  LevenbergMarquardtIk first(model, first_options);
  const IkResult start = first.solve(path[0], Eigen::VectorXd::Constant(model.dof(), 0.3));
  ASSERT_TRUE(start.converged);
  LevenbergMarquardtIk ik(model, options);
  const TrajectoryIkResult curved = track_trajectory(ik, path, start.q);
  const TrajectoryIkResult plain = track_without_history(model, options, path, start.q);
  EXPECT_EQ(curved.converged_steps, 90);
  EXPECT_LE(curved.iterations, plain.iterations);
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

// A path 3 mm off the planar arm's plane (the letter's z after shape noise): each step reaches
// the closest point within the plane and then gives up on the rest, every trial step
// rejected until the damping passes its maximum. The next step must not inherit that damping:
// it did, and from about 1e9 the arm stayed frozen for five or six steps, 1-7 cm from
// targets it reaches, then caught up and gave up again (the letter's paper search: final mean
// cost 35.9 -> 149.9).
TEST(TrackTrajectory, AStepThatGaveUpHandsNoDampingOn) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/planar3r.urdf"));
  IkOptions options;
  options.tolerance = 1e-4;
  const int T = 240;
  const double off_plane = 0.003;
  std::vector<Eigen::Isometry3d> path(T, Eigen::Isometry3d::Identity());
  for (int t = 0; t < T; ++t) {
    const double a = 2 * M_PI * t / T;
    path[t].translation() =
        Eigen::Vector3d(0.85 + 0.15 * std::cos(a), 0.35 + 0.15 * std::sin(a), off_plane);
  }
  LevenbergMarquardtIk first(model, options);
  const IkResult start = first.solve(path[0], Eigen::Vector3d(0.3, 0.5, 0.5));
  ASSERT_NEAR(start.error_norm, off_plane, 1e-4);
  LevenbergMarquardtIk ik(model, options);
  const TrajectoryIkResult result = track_trajectory(ik, path, start.q);
  for (int t = 0; t < T; ++t) EXPECT_LT(result.e[t], off_plane + 5e-4) << "step " << t;
}

}  // namespace
}  // namespace isoemp
