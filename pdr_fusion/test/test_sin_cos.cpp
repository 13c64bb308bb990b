#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "pdr_fusion/sin_cos.h"

namespace pdr_fusion {
namespace {

// The true values in extended precision (x86-64's 80-bit long double: 11 more bits than double).
long double trueSin(double x) { return std::sin(static_cast<long double>(x)); }
long double trueCos(double x) { return std::cos(static_cast<long double>(x)); }

TEST(SinCos, WithinTwoRoundingStepsOfTheTrueValuesOverTheHalfYawRange) {
  const double kBound = 4e-16;  // the header's figure: two rounding steps at 1 (2.2e-16 each)
  double worst_sin = 0.0, worst_cos = 0.0;
  auto check = [&](double x) {
    double s, c;
    sinCos(x, s, c);
    worst_sin = std::max(worst_sin, static_cast<double>(std::abs(s - trueSin(x))));
    worst_cos = std::max(worst_cos, static_cast<double>(std::abs(c - trueCos(x))));
  };
  const int n = 200000;
  for (int i = -n; i <= n; ++i) check(i * (0.5 * M_PI / n));  // a grid, the ends included
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.5 * M_PI, 0.5 * M_PI);
  for (int i = 0; i < 200000; ++i) check(u(rng));
  for (double x : {1e-300, -1e-300, 1e-9, std::nextafter(0.5 * M_PI, 0.0)}) check(x);
  EXPECT_LT(worst_sin, kBound);
  EXPECT_LT(worst_cos, kBound);
  std::printf("[ FIGURE ] sinCos on |x| <= pi/2: largest error sin %.2g, cos %.2g\n", worst_sin,
              worst_cos);
}

TEST(SinCos, ExactAtZeroAndSymmetric) {
  double s, c;
  sinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  for (double x : {0.1, 0.7, 1.3, 1.5}) {
    double s_neg, c_neg;
    sinCos(x, s, c);
    sinCos(-x, s_neg, c_neg);
    EXPECT_EQ(s_neg, -s) << x;
    EXPECT_EQ(c_neg, c) << x;
  }
}

TEST(SinCos, OutsideTheRangeIsLibms) {
  for (double x : {1.6, -1.6, 3.0, -3.14, 10.0, 1e6}) {
    double s, c;
    sinCos(x, s, c);
    EXPECT_EQ(s, std::sin(x)) << x;
    EXPECT_EQ(c, std::cos(x)) << x;
  }
  double s, c;
  sinCos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s));
  EXPECT_TRUE(std::isnan(c));
}

}  // namespace
}  // namespace pdr_fusion
