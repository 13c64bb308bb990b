// sin(x) and cos(x) together: the half yaw of every output orientation (pdr_fusion, |x| <= pi/2)
// and the heading of every particle's move (pdr_localization, any angle). A polynomial of about
// 40 instructions instead of libm's sincos (some 110 here).
#pragma once

#include <cmath>

namespace pdr_fusion {
namespace detail {

// sin(a) and cos(a) for |a| <= pi/4 (a little beyond is fine): Taylor series of sin(a) to
// a^15 / 15! and of cos(a) to a^16 / 16! (the first terms left out, a^17 / 17! and a^18 / 18!,
// are below 5e-17 there), in Horner form in a^2. Coefficients highest power first:
// (-1)^k / (2k + 1)! and (-1)^k / (2k)!.
[[gnu::always_inline]] inline void sinCosQuarter(double a, double& s, double& c) {
  constexpr double kSin[] = {-1.0 / 1307674368000, 1.0 / 6227020800, -1.0 / 39916800, 1.0 / 362880,
                             -1.0 / 5040,          1.0 / 120,        -1.0 / 6,        1.0};
  constexpr double kCos[] = {1.0 / 20922789888000,
                             -1.0 / 87178291200,
                             1.0 / 479001600,
                             -1.0 / 3628800,
                             1.0 / 40320,
                             -1.0 / 720,
                             1.0 / 24,
                             -1.0 / 2,
                             1.0};
  const double a2 = a * a;
  double sa = kSin[0], ca = kCos[0];
  for (int k = 1; k < 8; ++k) sa = sa * a2 + kSin[k];
  for (int k = 1; k < 9; ++k) ca = ca * a2 + kCos[k];
  s = sa * a;
  c = ca;
}

}  // namespace detail

// Error below 4e-16 within |x| <= pi/2 (two rounding steps of 1, 2.2e-16 each; libm's: 6e-17)
// and below 5e-16 for |x| < 1e6, tested against extended precision in test_sin_cos; beyond, and
// for inf and NaN, libm's. Inline: it runs in per-sample and per-particle loops.
[[gnu::always_inline]] inline void sinCos(double x, double& s, double& c) {
  double sa, ca;
  if (std::abs(x) <= 0.5 * M_PI) {
    // The half angle is within pi/4 without a reduction: its sine and cosine, then the
    // double-angle formulas.
    detail::sinCosQuarter(0.5 * x, sa, ca);
    s = 2.0 * sa * ca;
    c = (ca - sa) * (ca + sa);  // cos^2 - sin^2
    return;
  }
  if (!(std::abs(x) < 1e6)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // r = x - k pi/2, |r| <= pi/4, k the nearest integer (halves away from zero; by truncation,
  // not floor(), a libm call on baseline x86-64). pi/2 in three parts (Cody-Waite): the first
  // two have 31 and 32 significant bits, so k times each is exact for |k| < 2^21, and the
  // subtractions keep r's full precision (the parts' sum is within 1e-37 of pi/2).
  constexpr double kTwoOverPi = 0.63661977236758134;
  constexpr double kPio2a = 1.5707963267341256;      // 0x3FF921FB54400000
  constexpr double kPio2b = 6.077100506303966e-11;   // 0x3DD0B4611A600000
  constexpr double kPio2c = 2.0222662487959506e-21;  // 0x3BA3198A2E037073
  const double q = x * kTwoOverPi;
  const long long k = static_cast<long long>(q + std::copysign(0.5, q));
  const double kd = static_cast<double>(k);
  detail::sinCosQuarter(((x - kd * kPio2a) - kd * kPio2b) - kd * kPio2c, sa, ca);
  switch (k & 3) {  // x = r + k pi/2
    case 0:
      s = sa;
      c = ca;
      break;
    case 1:
      s = ca;
      c = -sa;
      break;
    case 2:
      s = -sa;
      c = -ca;
      break;
    default:
      s = -ca;
      c = sa;
      break;
  }
}

}  // namespace pdr_fusion
