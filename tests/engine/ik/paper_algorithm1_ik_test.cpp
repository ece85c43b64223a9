#include "ik/paper_algorithm1_ik.h"

#include <gtest/gtest.h>

#include "kinematics/forward_kinematics.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

TEST(PaperAlgorithm1Ik, ConvergesFromANearbySeed) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/lwr4.urdf"));
  IkOptions options;
  options.alpha = 0.5;
  options.max_iterations = 100;
  PaperAlgorithm1Ik ik(model, options);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.5);
  const Eigen::Isometry3d target = end_pose(model, q);
  const IkResult result = ik.solve(target, Eigen::VectorXd::Constant(7, 0.4));
  EXPECT_TRUE(result.converged) << result.error_norm;
  EXPECT_TRUE(model.within_limits(result.q));
}

TEST(PaperAlgorithm1Ik, RunsTheFixedIterationBudgetAndKeepsTheMinimumError) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/planar3r.urdf"));
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(2.0, 0.0, 0.0);  // out of reach (1.2 m)
  const Eigen::Vector3d seed(0.3, 0.3, 0.3);
  const double seed_error = (target.translation() - end_pose(model, seed).translation()).norm();
  IkOptions options;
  options.max_iterations = 30;
  for (double alpha : {0.3, 1.0, 1.9}) {  // 1.9 overshoots and oscillates
    options.alpha = alpha;
    PaperAlgorithm1Ik ik(model, options);
    const IkResult result = ik.solve(target, seed);
    EXPECT_EQ(result.iterations, 30);
    EXPECT_FALSE(result.converged);
    EXPECT_LE(result.error_norm, seed_error) << alpha;
    EXPECT_GE(result.error_norm, 0.8 - 1e-9) << alpha;  // never better than the reach allows
    // The returned configuration is the one whose error was reported.
    EXPECT_NEAR((target.translation() - end_pose(model, result.q).translation()).norm(),
                result.error_norm, 1e-12);
  }
}

}  // namespace
}  // namespace isoemp
