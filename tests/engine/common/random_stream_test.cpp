#include "common/random_stream.h"

#include <cmath>

#include <gtest/gtest.h>

namespace isoemp {
namespace {

// The stream is pinned: results for a seed must not change with the library or the platform.
TEST(RandomStream, FirstWordsOfSeedOneArePinned) {
  RandomStream rng(1);
  EXPECT_EQ(rng(), 0xcfc5d07f6f03c29bull);
  EXPECT_EQ(rng(), 0xbf424132963fe08dull);
  EXPECT_EQ(rng(), 0x19a37d5757aaf520ull);
  rng.seed(1);  // reseeding restarts the stream
  EXPECT_EQ(rng(), 0xcfc5d07f6f03c29bull);
}

TEST(RandomStream, UniformsAndNormalsHaveTheirMoments) {
  RandomStream rng(42);
  const int n = 400000;
  double su = 0, suu = 0, sz = 0, szz = 0, sz4 = 0;
  double lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    su += u;
    suu += u * u;
    const double z = rng.normal();
    sz += z;
    szz += z * z;
    sz4 += z * z * z * z;
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(su / n, 0.5, 0.003);
  EXPECT_NEAR(suu / n - 0.25, 1.0 / 12, 0.002);
  EXPECT_NEAR(sz / n, 0.0, 0.006);
  EXPECT_NEAR(szz / n, 1.0, 0.01);
  EXPECT_NEAR(sz4 / n, 3.0, 0.06);  // the normal's kurtosis
}

TEST(RandomStream, SeedsGiveIndependentStreams) {
  RandomStream a(7), b(8);
  int equal = 0;
  for (int i = 0; i < 1000; ++i) equal += a() == b() ? 1 : 0;
  EXPECT_EQ(equal, 0);
  RandomStream c(7), d(7);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(c.normal(), d.normal());
}

}  // namespace
}  // namespace isoemp
