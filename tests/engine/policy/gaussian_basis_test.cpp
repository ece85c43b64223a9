#include "policy/gaussian_basis.h"

#include <cstdlib>
#include <utility>

#include <gtest/gtest.h>

#include "common/error.h"
#include "demonstration/csv_demonstration_reader.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

TEST(GaussianBasis, RowsSumToOneAndCentresSpanTheDemonstration) {
  const GaussianBasis basis(360, 20);
  EXPECT_EQ(basis.Phi().rows(), 360);
  EXPECT_EQ(basis.Phi().cols(), 20);
  EXPECT_LT((basis.Phi().rowwise().sum().array() - 1.0).abs().maxCoeff(), 1e-12);
  // The first function dominates at t = 1, the last at t = T.
  Eigen::Index first, last;
  basis.Phi().row(0).maxCoeff(&first);
  basis.Phi().row(359).maxCoeff(&last);
  EXPECT_EQ(first, 0);
  EXPECT_EQ(last, 19);
}

TEST(GaussianBasis, FitsTheGolfSwingBelowOneMillimetreRms) {
  const Demonstration demo = read_csv_demonstration(test::asset("demos/golf_swing.csv"));
  const GaussianBasis basis(demo.samples(), 20);
  const Eigen::MatrixXd theta_S = basis.fit(demo.position);
  EXPECT_EQ(theta_S.rows(), 20);
  EXPECT_EQ(theta_S.cols(), 3);
  const Eigen::MatrixXd X_D = basis.reconstruct(theta_S);
  const double rms = std::sqrt((demo.position - X_D).rowwise().squaredNorm().mean());
  EXPECT_LT(rms, 1e-3);
}

TEST(GaussianBasis, ConstantOffsetsOfThetaShiftTheWholeTrajectory) {
  const GaussianBasis basis(100, 10);
  const Eigen::MatrixXd theta = Eigen::MatrixXd::Constant(10, 3, 0.25);
  EXPECT_LT((basis.reconstruct(theta).array() - 0.25).abs().maxCoeff(), 1e-12);
}

// The roll-outs' reconstruction into storage gives the bits of Eigen's matrix product, which
// it replaced, for up to three columns (the same sums in the same order; Eigen's kernel for
// four columns and more pairs the terms otherwise): every shipped scene stays as it was.
TEST(GaussianBasis, ReconstructsIntoStorageWithTheBitsOfEigensProduct) {
  std::srand(7);
  for (const auto& [T, N] : {std::pair{360, 20}, {363, 20}, {240, 80}, {1000, 10}}) {
    const GaussianBasis basis(T, N);
    for (int D : {1, 2, 3}) {
      const Eigen::MatrixXd theta = Eigen::MatrixXd::Random(N, D);
      const Eigen::MatrixXd expected = basis.Phi() * theta;
      Eigen::MatrixXd X_D = Eigen::MatrixXd::Constant(T, D, 7.0);  // storage reused
      basis.reconstruct(theta, X_D);
      ASSERT_EQ(X_D.rows(), T);
      ASSERT_EQ(X_D.cols(), D);
      EXPECT_TRUE((X_D.array() == expected.array()).all()) << "T " << T << " N " << N << " D " << D;
    }
  }
  Eigen::MatrixXd X_D;
  EXPECT_THROW(GaussianBasis(100, 10).reconstruct(Eigen::MatrixXd::Zero(9, 3), X_D), Error);
  // Into the weights' own storage, and with four columns: Phi theta all the same.
  const GaussianBasis square(20, 20);
  Eigen::MatrixXd theta = Eigen::MatrixXd::Random(20, 4);
  const Eigen::MatrixXd expected = square.Phi() * theta;
  square.reconstruct(theta, theta);
  EXPECT_LT((theta - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(GaussianBasis, RejectsImpossibleSizes) {
  EXPECT_THROW(GaussianBasis(1, 1), Error);
  EXPECT_THROW(GaussianBasis(10, 11), Error);
  EXPECT_THROW(GaussianBasis(10, 0), Error);
  EXPECT_THROW(GaussianBasis(10, 5, 0.0), Error);
}

}  // namespace
}  // namespace isoemp
