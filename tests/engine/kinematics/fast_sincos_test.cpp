#include "kinematics/fast_sincos.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace isoemp {
namespace {

// Within about an ulp of libm over joint angles, near the quadrant boundaries, for tiny
// angles (relative error) and beyond the reduction's range.
TEST(FastSincos, MatchesLibmToAboutAnUlp) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-50.0, 50.0);
  double worst = 0.0;
  auto check = [&](double x) {
    double s = 0.0, c = 0.0;
    fast_sincos(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  };
  for (int i = 0; i < 200000; ++i) check(angle(rng));
  for (int k = -40; k <= 40; ++k) {
    for (double d : {-1e-9, 0.0, 1e-9}) check(k * M_PI / 4 + d);
  }
  EXPECT_LE(worst, 2.5e-16);
  for (double x : {1e-8, -3e-5, 1e-300}) {
    double s = 0.0, c = 0.0;
    fast_sincos(x, s, c);
    EXPECT_NEAR(s / std::sin(x), 1.0, 2.5e-16) << x;
    EXPECT_EQ(c, std::cos(x)) << x;
  }
  for (double x : {3e6, -1e12}) {
    double s = 0.0, c = 0.0;
    fast_sincos(x, s, c);
    EXPECT_EQ(s, std::sin(x));
    EXPECT_EQ(c, std::cos(x));
  }
  double s = 0.0, c = 0.0;
  fast_sincos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

// The batch gives each lane exactly what fast_sincos gives it, also with a lane out of the
// reduction's range or NaN among them.
TEST(FastSincos, BatchMatchesOneAtATime) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-7.0, 7.0);
  for (int round = 0; round < 3; ++round) {
    double x[kSincosBatch], s[kSincosBatch], c[kSincosBatch];
    for (double& xi : x) xi = angle(rng);
    if (round == 1) x[3] = 5e6;
    if (round == 2) x[kSincosBatch - 1] = std::numeric_limits<double>::quiet_NaN();
    fast_sincos_batch(x, s, c);
    for (int i = 0; i < kSincosBatch; ++i) {
      double s1 = 0.0, c1 = 0.0;
      fast_sincos(x[i], s1, c1);
      if (std::isnan(x[i])) {
        EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i]));
        continue;
      }
      EXPECT_EQ(s[i], s1) << "round " << round << " lane " << i;
      EXPECT_EQ(c[i], c1) << "round " << round << " lane " << i;
    }
  }
}

}  // namespace
}  // namespace isoemp
