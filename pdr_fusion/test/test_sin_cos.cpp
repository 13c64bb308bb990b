#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "pdr_fusion/sin_cos.h"

namespace pdr_fusion {
namespace {

// The true values in extended precision (x86-64's 80-bit long double: 11 more bits than double;
// glibc reduces large long double arguments exactly).
long double trueSin(double x) { return std::sin(static_cast<long double>(x)); }
long double trueCos(double x) { return std::cos(static_cast<long double>(x)); }

struct WorstError {
  double sin = 0.0, cos = 0.0;
  void check(double x) {
    double s, c;
    sinCos(x, s, c);
    sin = std::max(sin, static_cast<double>(std::abs(s - trueSin(x))));
    cos = std::max(cos, static_cast<double>(std::abs(c - trueCos(x))));
  }
};

TEST(SinCos, WithinTwoRoundingStepsOfTheTrueValuesOverTheHalfYawRange) {
  const double kBound = 4e-16;  // the header's figure: two rounding steps at 1 (2.2e-16 each)
  WorstError e;
  const int n = 200000;
  for (int i = -n; i <= n; ++i) e.check(i * (0.5 * M_PI / n));  // a grid, the ends included
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.5 * M_PI, 0.5 * M_PI);
  for (int i = 0; i < 200000; ++i) e.check(u(rng));
  for (double x : {1e-300, -1e-300, 1e-9, std::nextafter(0.5 * M_PI, 0.0)}) e.check(x);
  EXPECT_LT(e.sin, kBound);
  EXPECT_LT(e.cos, kBound);
  std::printf("[ FIGURE ] sinCos on |x| <= pi/2: largest error sin %.2g, cos %.2g\n", e.sin, e.cos);
}

TEST(SinCos, ReducedArgumentsWithinTheBoundUpTo1e6) {
  const double kBound = 5e-16;  // the header's figure for |x| < 1e6
  WorstError e;
  std::mt19937_64 rng(8);
  // Particle headings (heading plus offset plus noise: a few turns), then ever wider ranges.
  for (double range : {7.0, 40.0, 1e3, 1e5, 9.99e5}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int i = 0; i < 200000; ++i) e.check(u(rng));
  }
  // The reduction's boundaries: each side of +-pi/2 (where it starts), of the odd multiples of
  // pi/4 (where k changes; ties go away from zero) and of the multiples of pi/2 (r = 0, where
  // the relative precision of r matters most), for small and large k.
  std::vector<double> centres = {0.5 * M_PI};
  for (long long m : {3LL, 4LL, 5LL, 6LL, 7LL, 8LL, 127LL, 128LL, 4001LL, 4002LL, 1273239LL}) {
    centres.push_back(m * (0.25 * M_PI));
  }
  for (double centre : centres) {
    ASSERT_LT(centre, 1e6);
    double lo = centre, hi = centre;
    for (int i = 0; i < 50; ++i) {
      for (double x : {lo, hi, -lo, -hi}) e.check(x);
      lo = std::nextafter(lo, 0.0);
      hi = std::nextafter(hi, 1e7);
    }
  }
  EXPECT_LT(e.sin, kBound);
  EXPECT_LT(e.cos, kBound);
  std::printf("[ FIGURE ] sinCos on pi/2 < |x| < 1e6: largest error sin %.2g, cos %.2g\n", e.sin,
              e.cos);
}

TEST(SinCos, ExactAtZeroAndSymmetric) {
  double s, c;
  sinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  for (double x : {0.1, 0.7, 1.3, 1.5, 1.6, 3.0, 4.7, 10.0, 123.4}) {
    double s_neg, c_neg;
    sinCos(x, s, c);
    sinCos(-x, s_neg, c_neg);
    EXPECT_EQ(s_neg, -s) << x;
    EXPECT_EQ(c_neg, c) << x;
  }
}

TEST(SinCos, QuadrantsAroundTheCircle) {
  // sin and cos of x and of x + pi have opposite signs, of x + 2 pi the same (to the rounding of
  // the shifted argument).
  for (double x : {0.3, 1.2, -0.9}) {
    double s0, c0, s1, c1, s2, c2;
    sinCos(x, s0, c0);
    sinCos(x + M_PI, s1, c1);
    sinCos(x + 2.0 * M_PI, s2, c2);
    EXPECT_NEAR(s1, -s0, 1e-15) << x;
    EXPECT_NEAR(c1, -c0, 1e-15) << x;
    EXPECT_NEAR(s2, s0, 1e-15) << x;
    EXPECT_NEAR(c2, c0, 1e-15) << x;
  }
}

TEST(SinCos, BeyondTheReductionRangeIsLibms) {
  for (double x : {1e6, -1e6, 3e7, 1e300}) {
    double s, c;
    sinCos(x, s, c);
    EXPECT_EQ(s, std::sin(x)) << x;
    EXPECT_EQ(c, std::cos(x)) << x;
  }
  for (double x :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    double s, c;
    sinCos(x, s, c);
    EXPECT_TRUE(std::isnan(s)) << x;
    EXPECT_TRUE(std::isnan(c)) << x;
  }
}

}  // namespace
}  // namespace pdr_fusion
