#include "cost/via_point_outcome.h"

#include <gtest/gtest.h>

namespace isoemp {
namespace {

// A straight line along x at 1 m/s, sampled every 0.1 s, rising 0.5 m/s in z.
Eigen::MatrixXd line() {
  Eigen::MatrixXd X(11, 3);
  for (int t = 0; t < 11; ++t) X.row(t) << 0.1 * t, 0.0, 0.05 * t;
  return X;
}

TEST(ViaPointOutcome, MissIsTheFkPathsDistanceAtTheViaStep) {
  ViaPoint on, off;
  on.time = 0.5;
  on.position = Eigen::Vector3d(0.5, 0.0, 0.25);
  off.time = 0.3;
  off.position = Eigen::Vector3d(0.3, 0.02, 0.15);  // 2 cm beside the path
  off.tolerance = 0.015;
  off.speed = 2.0;
  const auto o = via_point_outcomes({on, off}, line(), 0.1, {});
  ASSERT_EQ(o.size(), 2u);
  EXPECT_NEAR(o[0].miss_m, 0.0, 1e-12);
  EXPECT_TRUE(o[0].met);
  EXPECT_FALSE(o[0].speed_reached);
  EXPECT_DOUBLE_EQ(o[0].delivered_time, 0.5);  // no timing: the search's clock
  EXPECT_NEAR(o[1].miss_m, 0.02, 1e-12);
  EXPECT_FALSE(o[1].met);  // above its 1.5 cm
  ASSERT_TRUE(o[1].speed_reached);
  EXPECT_NEAR(*o[1].speed_reached, 1.0, 1e-12);  // horizontal only: z's rise is left out
}

TEST(ViaPointOutcome, TakesTheDeliveredTimesTheCallerGives) {
  ViaPoint v;
  v.time = 0.5;
  v.position = Eigen::Vector3d(0.5, 0.0, 0.25);
  const auto o = via_point_outcomes({v}, line(), 0.1, {1.25});
  EXPECT_DOUBLE_EQ(o[0].time, 0.5);
  EXPECT_DOUBLE_EQ(o[0].delivered_time, 1.25);
}

TEST(ViaPointOutcome, TimesOutsideThePathClampToItsEnds) {
  EXPECT_EQ(via_point_step(-1.0, 0.1, 11), 0);
  EXPECT_EQ(via_point_step(0.449, 0.1, 11), 4);
  EXPECT_EQ(via_point_step(5.0, 0.1, 11), 10);
}

}  // namespace
}  // namespace isoemp
