#pragma once

#include <cmath>

namespace isoemp {

// sin and cos of one angle together, inline and branch-light: forward kinematics needs both
// for every joint of every IK iteration, where libm's sincos call was a fifth of the time.
// The angle is reduced to r in [-pi/4, pi/4] by the nearest multiple of pi/2 (Cody-Waite,
// pi/2 split in three so that n * the first two parts are exact for |n| < 2^20), then the
// Taylor series to r^17 and r^16, whose truncation error there is below 3e-18: within about
// an ulp of std::sin and std::cos. Beyond |x| = 1e6 rad (no joint turns that far) it defers
// to libm.
//
// fast_sincos_in_range: the reduction, the series and the quadrant without a branch, so that
// a loop of them vectorizes; for |x| < 1e6 only.
inline void fast_sincos_in_range(double x, double& s, double& c) {
  constexpr double kTwoOverPi = 0.6366197723675814;
  constexpr double kPio2Hi = 0x1.921fb54400000p+0;    // 33 bits of pi/2
  constexpr double kPio2Mid = 0x1.0b4611a600000p-34;  // the next 33
  constexpr double kPio2Lo = 0x1.3198a2e037073p-69;   // the rest
  // Round to nearest by adding and subtracting 1.5 * 2^52 (exact for |x| < 2^51; IEEE
  // arithmetic, which the project never relaxes, keeps it from being folded away): inline,
  // where std::nearbyint is a libm call without SSE 4.1.
  constexpr double kRound = 0x1.8p52;
  const double n = (x * kTwoOverPi + kRound) - kRound;
  const double r = ((x - n * kPio2Hi) - n * kPio2Mid) - n * kPio2Lo;
  const double z = r * r;
  // sin r = r + r z (-1/3! + z/5! - ...) and cos r = 1 - z/2 + z^2 (1/4! - z/6! + ...), the
  // brackets by Horner in z (loops of constant length: unrolled).
  constexpr double kSin[] = {-1.0 / 6,
                             1.0 / 120,
                             -1.0 / 5040,
                             1.0 / 362880,
                             -1.0 / 39916800,
                             1.0 / 6227020800,
                             -1.0 / 1307674368000.0,
                             1.0 / 355687428096000.0};
  constexpr double kCos[] = {
      1.0 / 24,        -1.0 / 720,           1.0 / 40320,           -1.0 / 3628800,
      1.0 / 479001600, -1.0 / 87178291200.0, 1.0 / 20922789888000.0};
  double ps = kSin[7];
  for (int i = 6; i >= 0; --i) ps = ps * z + kSin[i];
  double pc = kCos[6];
  for (int i = 5; i >= 0; --i) pc = pc * z + kCos[i];
  const double sr = r + r * z * ps;
  const double cr = 1.0 - 0.5 * z + z * z * pc;
  // Quadrant n mod 4: odd ones swap sine and cosine; 2 and 3 negate the sine, 1 and 2 the
  // cosine.
  const int quadrant = static_cast<int>(n);
  const double s_r = (quadrant & 1) ? cr : sr;
  const double c_r = (quadrant & 1) ? sr : cr;
  s = (quadrant & 2) ? -s_r : s_r;
  c = ((quadrant + 1) & 2) ? -c_r : c_r;
}

// Any x.
inline void fast_sincos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e6)) {  // also NaN
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  fast_sincos_in_range(x, s, c);
}

// fast_sincos of x[0 .. kSincosBatch), side by side in vector registers: forward
// kinematics computes every joint's pair this way (141 -> 120 ns per LWR 4+ pass).
constexpr int kSincosBatch = 8;
// Sines into s and cosines into c of the kSincosBatch angles x [rad].
inline void fast_sincos_batch(const double* x, double* s, double* c) {
  bool in_range = true;
  for (int i = 0; i < kSincosBatch; ++i) in_range &= std::abs(x[i]) < 1e6;
  if (!in_range) {
    for (int i = 0; i < kSincosBatch; ++i) fast_sincos(x[i], s[i], c[i]);
    return;
  }
  for (int i = 0; i < kSincosBatch; ++i) fast_sincos_in_range(x[i], s[i], c[i]);
}

}  // namespace isoemp
