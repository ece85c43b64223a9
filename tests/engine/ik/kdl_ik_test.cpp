#include "ik/kdl_ik.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "kinematics/forward_kinematics.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

TEST(KdlIk, BothVariantsSolveANearbyPoseOnTheSameChainIncludingTheTool) {
  RobotModel model = RobotModel::from_urdf_file(test::asset("robots/irb140.urdf"));
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() = Eigen::Vector3d(0, 0, 0.12);
  model.set_tool(tool);
  IkOptions options;
  options.mode = IkMode::kPose;
  Eigen::VectorXd q(6);
  q << 0.2, 0.3, -0.2, 0.4, 0.5, 0.1;
  const Eigen::Isometry3d target = end_pose(model, q);
  for (IkMethod method : {IkMethod::kKdlNrJl, IkMethod::kKdlLma}) {
    options.tolerance = method == IkMethod::kKdlLma ? 1e-5 : 1e-6;
    const auto ik = make_ik_solver(method, model, options);
    const IkResult result = ik->solve(target, q + Eigen::VectorXd::Constant(6, 0.05));
    EXPECT_LT(result.error_norm, 1e-5) << ik_method_name(method);
  }
}

TEST(KdlIk, NrJlRefusesPositionModeWithAClearMessage) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/lwr4.urdf"));
  IkOptions options;
  options.mode = IkMode::kPosition;
  EXPECT_THROW(make_ik_solver(IkMethod::kKdlNrJl, model, options), Error);
  EXPECT_NO_THROW(make_ik_solver(IkMethod::kKdlLma, model, options));
}

TEST(IkMethodNames, RoundTripAndRejectUnknown) {
  for (IkMethod m : {IkMethod::kLevenbergMarquardt, IkMethod::kPaperAlgorithm1, IkMethod::kKdlNrJl,
                     IkMethod::kKdlLma}) {
    EXPECT_EQ(ik_method_from_name(ik_method_name(m), "test"), m);
  }
  EXPECT_THROW(ik_method_from_name("newton", "ik.method"), Error);
}

}  // namespace
}  // namespace isoemp
