// Forward kinematics, the Jacobian, a warm-started IK solve and a whole roll-out (the noise,
// IK tracking, the cost) must not touch the heap once their workspaces exist: count malloc
// calls by interposing glibc's allocator.
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <random>

#include <gtest/gtest.h>

#include "ik/levenberg_marquardt_ik.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/geometric_jacobian.h"
#include "optim/exploration_noise.h"
#include "optim/rollout.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"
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

// One noisy roll-out as the optimizer runs it: draw the noise, add it to theta, track the
// trajectory, price it. Only the first may size the workspace, the result and the scratch.
long rollout_allocations(const Scene& scene, int rollouts) {
  const std::shared_ptr<Problem> problem = build_problem(scene);
  const Problem& p = *problem;
  RolloutWorkspace workspace(p);
  Rollout out;
  const ExplorationNoise noise(p.basis.N(), p.exploration);
  PolicyParameters eps, sample;
  eps.theta_S.resize(p.theta0.theta_S.rows(), p.theta0.theta_S.cols());
  sample.theta_S = p.theta0.theta_S;
  auto rollout = [&](int i) {
    std::mt19937_64 rng(derive_seed(p.optimizer.seed, 0, i));
    noise.sample(rng, eps.theta_L, eps.theta_S);
    sample.theta_L = p.theta0.theta_L + eps.theta_L;
    sample.theta_S = p.theta0.theta_S + eps.theta_S;
    run_rollout(p, sample, rng(), workspace, out);
  };
  rollout(0);
  allocations = 0;
  counting = true;
  for (int i = 1; i <= rollouts; ++i) rollout(i);
  counting = false;
  EXPECT_GT(out.ik.iterations, 0) << scene.name;
  EXPECT_TRUE(std::isfinite(out.cost.total)) << scene.name;
  return allocations.load();
}

TEST(Allocation, RolloutsAllocateNothingInPathMode) {
  EXPECT_EQ(rollout_allocations(load_scene(test::asset("scenes/golf_lwr4.json")), 5), 0);
}

TEST(Allocation, RolloutsAllocateNothingInArmMode) {
  // Arm collision places every link at every step from the IK's kept joint frames.
  EXPECT_EQ(rollout_allocations(load_scene(test::asset("scenes/golf_lwr4_arm.json")), 3), 0);
}

TEST(Allocation, RolloutsAllocateNothingInPoseModeWithAnOrientedViaPoint) {
  Scene scene = load_scene(test::asset("scenes/golf_lwr4.json"));
  scene.ik.mode = IkMode::kPose;
  scene.via_points.front().orientation = Eigen::Matrix3d::Identity();
  EXPECT_EQ(rollout_allocations(scene, 3), 0);
}

}  // namespace
}  // namespace isoemp
