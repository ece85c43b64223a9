// Forward kinematics, the Jacobian and a warm-started IK solve must not touch the heap once
// their workspaces exist: count malloc calls by interposing glibc's allocator.
#include <atomic>
#include <cstdlib>
#include <random>

#include <gtest/gtest.h>

#include "ik/levenberg_marquardt_ik.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/geometric_jacobian.h"
#include "support/test_paths.h"

extern "C" void* __libc_malloc(size_t);
namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace
extern "C" void* malloc(size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1);
  return __libc_malloc(size);
}

namespace isoemp {
namespace {

TEST(Allocation, FkJacobianAndWarmIkAllocateNothing) {
  const RobotModel model = RobotModel::from_urdf_file(test::asset("robots/lwr4.urdf"));
  KinematicsWorkspace ws(model);
  Jacobian J(6, model.dof());
  IkOptions options;
  options.mode = IkMode::kPose;
  LevenbergMarquardtIk ik(model, options);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.3);
  Eigen::VectorXd q_target = Eigen::VectorXd::Constant(7, 0.31);
  const Eigen::Isometry3d target = end_pose(model, q_target);
  IkResult result;
  ik.solve(target, q, result);  // sizes the result once

  allocations = 0;
  counting = true;
  for (int i = 0; i < 100; ++i) {
    forward_kinematics(model, q, ws);
    geometric_jacobian(model, ws, J);
    ik.solve(target, q, result);
  }
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_TRUE(result.converged);
}

}  // namespace
}  // namespace isoemp
