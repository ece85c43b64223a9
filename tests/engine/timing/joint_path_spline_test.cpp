#include "timing/joint_path_spline.h"

#include <cmath>

#include <gtest/gtest.h>

namespace isoemp {
namespace {

TEST(JointPathSpline, PassesThroughEverySampleWithTheStepsSlopeAtTheEnds) {
  const int T = 40;
  const double h = 0.05;
  Eigen::MatrixXd q(T, 2);
  for (int k = 0; k < T; ++k) q.row(k) << std::sin(0.2 * k), 0.1 * k;
  const JointPathSpline path(q, h);
  EXPECT_TRUE(path.moves());
  EXPECT_DOUBLE_EQ(path.length(), h * (T - 1));
  Eigen::VectorXd p(2), d(2), dd(2);
  for (int k = 0; k < T; ++k) {
    path.evaluate(k * h, p, d, dd);
    EXPECT_NEAR((p - q.row(k).transpose()).norm(), 0.0, 1e-12) << k;
  }
  path.evaluate(0.0, p, d, dd);
  EXPECT_NEAR((d - path.begin_slope()).norm(), 0.0, 1e-12);
  path.evaluate(path.length(), p, d, dd);
  EXPECT_NEAR((d - path.end_slope()).norm(), 0.0, 1e-12);
  // A straight run of samples is a straight line.
  Eigen::MatrixXd line(10, 1);
  for (int k = 0; k < 10; ++k) line(k, 0) = 0.3 * k;
  const JointPathSpline straight(line, 0.1);
  straight.evaluate(0.37, p.head(1), d.head(1), dd.head(1));
  EXPECT_NEAR(p[0], 1.11, 1e-12);
  EXPECT_NEAR(d[0], 3.0, 1e-12);
  EXPECT_NEAR(dd[0], 0.0, 1e-9);
  // C2 inside: the second derivative is continuous across a knot, the slope matches a
  // difference quotient.
  Eigen::VectorXd p1(2), d1(2), dd1(2);
  path.evaluate(10 * h - 1e-9, p, d, dd);
  path.evaluate(10 * h + 1e-9, p1, d1, dd1);
  EXPECT_NEAR((dd - dd1).norm(), 0.0, 1e-6);
  EXPECT_NEAR((p1 - p).norm() / 2e-9, d.norm(), 1e-4);
}

TEST(JointPathSpline, RestsBeforeAndAfterTheMotionStayExactlyPut) {
  Eigen::MatrixXd q(12, 1);
  q << 1, 1, 1, 1.5, 2, 2.5, 3, 3, 3, 3, 3, 3;
  const JointPathSpline path(q, 0.1);
  EXPECT_DOUBLE_EQ(path.motion_begin(), 0.2);
  EXPECT_DOUBLE_EQ(path.motion_end(), 0.6);
  Eigen::VectorXd p(1), d(1), dd(1);
  for (double s : {0.0, 0.1, 0.19}) {
    path.evaluate(s, p, d, dd);
    EXPECT_EQ(p[0], 1.0);
    EXPECT_EQ(d[0], 0.0);
    EXPECT_EQ(dd[0], 0.0);
  }
  for (double s : {0.61, 0.9, 1.1}) {
    path.evaluate(s, p, d, dd);
    EXPECT_EQ(p[0], 3.0);
    EXPECT_EQ(d[0], 0.0);
  }
}

TEST(JointPathSpline, APathThatNeverMovesIsOneRest) {
  const JointPathSpline path(Eigen::MatrixXd::Constant(5, 3, 0.7), 0.1);
  EXPECT_FALSE(path.moves());
  EXPECT_EQ(path.position(0.25), Eigen::VectorXd::Constant(3, 0.7));
  const JointPathSpline single(Eigen::MatrixXd::Constant(1, 2, 0.1), 0.1);
  EXPECT_FALSE(single.moves());
}

}  // namespace
}  // namespace isoemp
