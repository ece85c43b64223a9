#include "ik/levenberg_marquardt_ik.h"

#include <chrono>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "ik/random_configuration.h"
#include "kinematics/forward_kinematics.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

struct Case {
  const char* robot;
  IkMode mode;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.robot << (c.mode == IkMode::kPose ? " pose" : " position");
}

class RandomRecovery : public ::testing::TestWithParam<Case> {};

// FK poses of random configurations, solved from other random configurations.
TEST_P(RandomRecovery, SucceedsAtLeast995PercentWithRestartsAndRespectsLimits) {
  const RobotModel model =
      RobotModel::from_urdf_file(test::asset(std::string("robots/") + GetParam().robot + ".urdf"));
  IkOptions options;
  options.mode = GetParam().mode;
  options.restarts = 50;
  options.seed = 11;
  LevenbergMarquardtIk ik(model, options);
  std::mt19937_64 rng(5);
  Eigen::VectorXd q(model.dof()), seed(model.dof());
  const int trials = 1000;
  int successes = 0;
  IkResult result;
  for (int i = 0; i < trials; ++i) {
    random_configuration(model, rng, q);
    random_configuration(model, rng, seed);
    const Eigen::Isometry3d target = end_pose(model, q);
    ik.solve(target, seed, result);
    ASSERT_TRUE(model.within_limits(result.q)) << "trial " << i;
    ASSERT_TRUE(std::isfinite(result.error_norm));
    if (result.converged) {
      ++successes;
      // The reported residual is the real one.
      const Eigen::Isometry3d reached = end_pose(model, result.q);
      EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-6);
    }
  }
  EXPECT_GE(successes, 0.995 * trials);
}

INSTANTIATE_TEST_SUITE_P(Robots, RandomRecovery,
                         ::testing::Values(Case{"lwr4", IkMode::kPose},
                                           Case{"lwr4", IkMode::kPosition},
                                           Case{"irb140", IkMode::kPose},
                                           Case{"scara", IkMode::kPosition},
                                           Case{"planar3r", IkMode::kPosition}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.robot) +
                                  (info.param.mode == IkMode::kPose ? "_pose" : "_position");
                         });

TEST(LevenbergMarquardtIk, UnreachableTargetEndsQuicklyWithItsBestResidual) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/lwr4.urdf"));
  IkOptions options;  // position mode, no restarts: as in trajectory tracking
  options.max_iterations = 100;
  LevenbergMarquardtIk ik(model, options);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0.5, 0.4);  // reach is about 1.18 m from the A2 axis
  const IkResult result = ik.solve(far, Eigen::VectorXd::Constant(7, 0.2));
  EXPECT_FALSE(result.converged);
  EXPECT_TRUE(std::isfinite(result.error_norm));
  EXPECT_TRUE(result.q.allFinite());
  EXPECT_LT(result.iterations, 100);  // stall detection ends it before the cap
  // The best residual is the distance from the target to the arm's reach, roughly.
  const double reach_point_distance =
      (far.translation() - Eigen::Vector3d(0, 0, 0.3105)).norm() - 0.868;
  EXPECT_NEAR(result.error_norm, reach_point_distance, 0.05);
  EXPECT_NEAR(result.error_norm, result.error.norm(), 1e-12);
}

TEST(LevenbergMarquardtIk, PoseModeWeighsOrientationAndReportsBothErrors) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/irb140.urdf"));
  IkOptions options;
  options.mode = IkMode::kPose;
  options.orientation_weight = 0.5;
  options.restarts = 10;
  LevenbergMarquardtIk ik(model, options);
  Eigen::VectorXd q(6);
  q << 0.3, 0.2, -0.4, 0.5, 0.6, -0.2;
  const Eigen::Isometry3d target = end_pose(model, q);
  const IkResult result = ik.solve(target, Eigen::VectorXd::Zero(6));
  ASSERT_TRUE(result.converged);
  ASSERT_EQ(result.error.size(), 6);
  const Eigen::Isometry3d reached = end_pose(model, result.q);
  EXPECT_LT(Eigen::AngleAxisd(reached.linear().transpose() * target.linear()).angle(), 1e-5);
}

TEST(LevenbergMarquardtIk, SeedsOutsideTheLimitsAreClampedFirst) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/planar3r.urdf"));
  IkOptions options;
  LevenbergMarquardtIk ik(model, options);
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(0.6, 0.5, 0.0);
  const IkResult result = ik.solve(target, Eigen::Vector3d(3.0, -3.0, 3.0));
  EXPECT_TRUE(model.within_limits(result.q));
  EXPECT_TRUE(result.converged);
}

TEST(LevenbergMarquardtIk, SameSeedSameAnswer) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/lwr4.urdf"));
  IkOptions options;
  options.mode = IkMode::kPose;
  options.restarts = 20;
  Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.7);
  const Eigen::Isometry3d target = end_pose(model, q);
  LevenbergMarquardtIk a(model, options);
  const std::unique_ptr<IkSolver> b = a.clone();
  const Eigen::VectorXd seed = -q;
  EXPECT_EQ(a.solve(target, seed).q, b->solve(target, seed).q);
}

}  // namespace
}  // namespace isoemp
