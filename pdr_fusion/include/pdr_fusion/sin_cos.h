// sin(x) and cos(x) together, for the half yaw of every output orientation (|x| <= pi/2): a
// polynomial of about 40 instructions instead of libm's sincos (some 110 here, 5 % of the
// pipeline's). Outside [-pi/2, pi/2] (or NaN) libm's.
#pragma once

#include <cmath>

namespace pdr_fusion {

// Within |x| <= pi/2 the error is below 4e-16 (under two rounding steps of 1, 2.2e-16 each;
// libm's: 6e-17), tested against extended precision in test_sin_cos.
inline void sinCos(double x, double& s, double& c) {
  if (!(std::abs(x) <= 0.5 * M_PI)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // Half the angle, |a| <= pi/4: Taylor series of sin(a) to a^15 / 15! and of cos(a) to
  // a^16 / 16! (the first terms left out, a^17 / 17! and a^18 / 18!, are below 5e-17 there),
  // in Horner form in a^2; then the double-angle formulas. Coefficients highest power first:
  // (-1)^k / (2k + 1)! and (-1)^k / (2k)!.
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
  const double a = 0.5 * x;
  const double a2 = a * a;
  double sa = kSin[0], ca = kCos[0];
  for (int k = 1; k < 8; ++k) sa = sa * a2 + kSin[k];
  for (int k = 1; k < 9; ++k) ca = ca * a2 + kCos[k];
  sa *= a;
  s = 2.0 * sa * ca;
  c = (ca - sa) * (ca + sa);  // cos^2 - sin^2
}

}  // namespace pdr_fusion
