#include "kinematics/geometric_jacobian.h"

#include <random>

#include <gtest/gtest.h>

#include "ik/pose_error.h"
#include "ik/random_configuration.h"
#include "kinematics/forward_kinematics.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

class JacobianOf : public ::testing::TestWithParam<const char*> {};

TEST_P(JacobianOf, MatchesCentralFiniteDifferencesOfFk) {
  const RobotModel model =
      RobotModel::from_urdf_file(test::asset(std::string("robots/") + GetParam() + ".urdf"));
  std::mt19937_64 rng(3);
  KinematicsWorkspace ws(model);
  Jacobian J;
  Eigen::VectorXd q(model.dof());
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    random_configuration(model, rng, q);
    forward_kinematics(model, q, ws);
    geometric_jacobian(model, ws, J);
    for (int i = 0; i < model.dof(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d Tp = end_pose(model, qp);
      const Eigen::Isometry3d Tm = end_pose(model, qm);
      const Eigen::Vector3d v = (Tp.translation() - Tm.translation()) / (2 * h);
      // Angular velocity: rotation vector taking Tm to Tp, over 2h.
      const Eigen::Vector3d w = rotation_error(Tp.linear(), Tm.linear()) / (2 * h);
      EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-6) << "joint " << i;
      EXPECT_LT((J.col(i).tail<3>() - w).norm(), 1e-6) << "joint " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, JacobianOf,
                         ::testing::Values("lwr4", "irb140", "scara", "planar3r"));

}  // namespace
}  // namespace isoemp
