#include "optim/rigid_fit.h"

#include <random>

#include <gtest/gtest.h>

namespace isoemp {
namespace {

Eigen::MatrixXd apply(const Eigen::Isometry3d& T, const Eigen::MatrixXd& X) {
  return (X * T.linear().transpose()).rowwise() + T.translation().transpose();
}

double misfit(const Eigen::Isometry3d& T, const Eigen::MatrixXd& from, const Eigen::MatrixXd& to) {
  return (to - apply(T, from)).squaredNorm();
}

Eigen::MatrixXd random_points(int n, bool planar, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 0.1);
  Eigen::MatrixXd X(n, 3);
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) X(i, c) = (planar && c == 2) ? 0.0 : normal(rng);
  }
  return X;
}

TEST(RigidFit, RecoversAnyRigidPlacementWhenTheRotationIsFree) {
  const Eigen::MatrixXd D = random_points(40, false, 1);
  LocationParameters theta;
  theta << 0.4, -0.2, 0.7, 0.3, -0.5, 2.0;
  const Eigen::Isometry3d T = location_to_transform(theta);
  const Eigen::Isometry3d fit = rigid_fit(D, apply(T, D));
  EXPECT_TRUE(fit.matrix().isApprox(T.matrix(), 1e-9)) << fit.matrix();
  EXPECT_NEAR(fit.linear().determinant(), 1.0, 1e-12);
}

TEST(RigidFit, IsTheLeastSquaresPlacementOfNoisyPoints) {
  const Eigen::MatrixXd D = random_points(60, false, 2);
  LocationParameters theta;
  theta << 0.1, 0.2, -0.3, -0.4, 0.2, -1.0;
  const Eigen::MatrixXd to =
      apply(location_to_transform(theta), D) + 0.02 * random_points(60, false, 3);
  const Eigen::Isometry3d fit = rigid_fit(D, to);
  const double best = misfit(fit, D, to);
  // Any small turn or shift of the fit fits worse.
  for (int i = 0; i < 6; ++i) {
    for (double h : {-1e-3, 1e-3}) {
      LocationParameters p = transform_to_location(fit);
      p[i] += h;
      EXPECT_GT(misfit(location_to_transform(p), D, to), best) << i << " " << h;
    }
  }
}

TEST(RigidFit, KeepsLockedComponentsAndNeverMirrorsAPlanarSet) {
  const Eigen::MatrixXd D = random_points(30, true, 4);
  LocationParameters start;
  start << 0.9, 0.3, 0.0, 0.0, 0.0, 0.1;
  const std::array<bool, 6> planar = {false, false, true, true, true, false};  // z, roll, pitch
  LocationParameters theta = start;
  theta[0] += 0.05;
  theta[1] -= 0.03;
  theta[5] = -0.7;
  const Eigen::Isometry3d T = location_to_transform(theta);
  EXPECT_TRUE(rigid_fit(D, apply(T, D), start, planar).matrix().isApprox(T.matrix(), 1e-9));

  // D mirrored in its plane: a free rotation turns the plane over to match it better; with
  // roll and pitch locked the fit stays a turn about z.
  Eigen::MatrixXd mirrored = D;
  mirrored.col(0) *= -1.0;
  const Eigen::Isometry3d free = rigid_fit(D, mirrored);
  EXPECT_LT(free.linear()(2, 2), 0.0);
  const Eigen::Isometry3d yaw_only = rigid_fit(D, mirrored, start, planar);
  EXPECT_NEAR(yaw_only.linear()(2, 2), 1.0, 1e-12);
  EXPECT_EQ(yaw_only.translation().z(), start[2]);
  EXPECT_LT(misfit(free, D, mirrored), misfit(yaw_only, D, mirrored));

  // A locked translation keeps its value, the free ones still fit.
  std::array<bool, 6> x_locked = planar;
  x_locked[0] = true;
  const Eigen::Isometry3d fit = rigid_fit(D, apply(T, D), start, x_locked);
  EXPECT_EQ(fit.translation().x(), start[0]);
  EXPECT_NEAR(transform_to_location(fit)[5], theta[5], 0.2);

  // Everything locked: the start itself.
  const std::array<bool, 6> all = {true, true, true, true, true, true};
  EXPECT_TRUE(rigid_fit(D, apply(T, D), start, all)
                  .matrix()
                  .isApprox(location_to_transform(start).matrix(), 1e-15));
}

double distances(const Eigen::Isometry3d& T, const Eigen::MatrixXd& from,
                 const Eigen::MatrixXd& to) {
  return (to - apply(T, from)).rowwise().norm().sum();
}

TEST(RigidFit, ByDistancesKeepsTheShapeWherePartOfItLeft) {
  // A planar path that follows D rigidly placed but for a quarter of it, pulled 5 cm aside
  // (the part of a letter an arm cannot reach).
  const Eigen::MatrixXd D = random_points(80, true, 5);
  LocationParameters start = LocationParameters::Zero();
  const std::array<bool, 6> planar = {false, false, true, true, true, false};
  LocationParameters theta = start;
  theta << 0.3, -0.1, 0.0, 0.0, 0.0, 0.4;
  const Eigen::Isometry3d T = location_to_transform(theta);
  Eigen::MatrixXd to = apply(T, D);
  to.topRows(20).col(0).array() += 0.05;
  const Eigen::Isometry3d squares = rigid_fit(D, to, start, planar);
  const Eigen::Isometry3d fit = rigid_fit_distances(D, to, start, planar);
  // The squares spread the miss over all of D; the distances leave it where it is.
  EXPECT_GT((squares.translation() - T.translation()).norm(), 5e-3);
  EXPECT_LT((fit.translation() - T.translation()).norm(), 1e-4);
  EXPECT_LT(distances(fit, D, to), distances(squares, D, to));
  EXPECT_NEAR(distances(fit, D, to), 20 * 0.05, 1e-3);
  // No turn or shift of it sums less.
  for (int i : {0, 1, 5}) {
    for (double h : {-1e-3, 1e-3}) {
      LocationParameters p = transform_to_location(fit);
      p[i] += h;
      EXPECT_GT(distances(location_to_transform(p), D, to), distances(fit, D, to)) << i;
    }
  }
}

}  // namespace
}  // namespace isoemp
