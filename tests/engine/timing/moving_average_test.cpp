// The moving average of a clock: the bang-coast-bang clock becomes the S-curve, tau longer,
// within the clock's pace, at rest with zero acceleration at both ends.
#include "timing/moving_average.h"

#include <cmath>

#include <gtest/gtest.h>

namespace isoemp {
namespace {

// Rest to rest over 2 m: 1 m/s^2 up to 1 m/s, a coast, then down; on a fine grid in s.
TimeParameterization bang_coast_bang() {
  const int N = 2000;
  Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(N + 1, 0.0, 2.0), x(N + 1);
  for (int i = 0; i <= N; ++i) x[i] = std::min({2.0 * s[i], 1.0, 2.0 * (2.0 - s[i])});
  return TimeParameterization(s, x);
}

TEST(MovingAverage, TurnsBangCoastBangIntoTheSCurveTauLonger) {
  const TimeParameterization clock = bang_coast_bang();
  ASSERT_NEAR(clock.duration(), 3.0, 1e-3);  // d / v + v / a
  const double tau = 0.25, step = 1e-3;
  const TimeParameterization averaged = moving_average(clock, 0.0, 2.0, tau, step);
  EXPECT_NEAR(averaged.duration(), 3.0 + tau, 2e-3);
  EXPECT_DOUBLE_EQ(averaged.grid()[0], 0.0);
  EXPECT_DOUBLE_EQ(averaged.grid()[averaged.grid().size() - 1], 2.0);
  // Within the clock's pace; at rest at both ends, leaving with zero acceleration: the
  // pace after one step is the average of a ramp over its first step, a / 2 step^2 / tau.
  double max_pace = 0.0;
  for (double t = 0.0; t <= averaged.duration(); t += 0.01)
    max_pace = std::max(max_pace, averaged.pace(t));
  EXPECT_LE(max_pace, 1.0 + 1e-9);
  EXPECT_GT(max_pace, 0.999);
  EXPECT_EQ(averaged.x()[0], 0.0);
  EXPECT_NEAR(averaged.pace(step), 0.5 * step * step / tau, 1e-6);
  // The acceleration ramps at a / tau (the jerk): halfway up the ramp, a / 2.
  const double a_mid = (averaged.pace(tau / 2 + 1e-3) - averaged.pace(tau / 2 - 1e-3)) / 2e-3;
  EXPECT_NEAR(a_mid, 0.5, 0.02);
}

TEST(MovingAverage, KeepsThePointsBeforeAndAfterTheMotion) {
  // At pace 1 over [0, 1], down to rest at 1, the motion to 3, at rest again, then pace 1.
  Eigen::VectorXd s(5), x(5);
  s << 0.0, 1.0, 2.0, 3.0, 4.0;
  x << 1.0, 0.0, 1.0, 0.0, 1.0;
  const TimeParameterization clock(s, x);
  const TimeParameterization averaged = moving_average(clock, 1.0, 3.0, 0.5, 0.01);
  EXPECT_EQ(averaged.grid()[0], 0.0);
  EXPECT_EQ(averaged.x()[0], 1.0);
  EXPECT_EQ(averaged.grid()[averaged.grid().size() - 1], 4.0);
  EXPECT_NEAR(averaged.duration(), clock.duration() + 0.5, 0.01);
  EXPECT_NEAR(averaged.delivered_time(1.0), clock.delivered_time(1.0), 1e-12);
}

}  // namespace
}  // namespace isoemp
