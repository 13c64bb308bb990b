// The ziggurat normal sampler against the standard normal distribution: moments, the
// Kolmogorov-Smirnov distance to Phi, and the share drawn from the tail beyond the ziggurat's
// base layer (where a wrong tail would show first).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "pdr_localization/motion_model.h"
#include "pdr_localization/normal_sampler.h"

namespace pdr_localization {
namespace {

double phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(NormalSampler, MatchesTheStandardNormal) {
  RandomEngine rng(42);
  const NormalSampler n01;
  const int n = 1000000;
  std::vector<double> v(n);
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  long tail = 0;
  for (double& x : v) {
    x = n01(rng);
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    if (std::fabs(x) > 3.6541528853610088) ++tail;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // Standard errors: mean 1/sqrt(n) = 0.001, variance sqrt(2/n) = 0.0014, 4th moment
  // sqrt(96/n) = 0.0098; 5 standard errors each.
  EXPECT_NEAR(mean, 0.0, 0.005);
  EXPECT_NEAR(var, 1.0, 0.007);
  EXPECT_NEAR(sum4 / n, 3.0, 0.05);
  // P(|x| > r) = 2 (1 - Phi(r)) = 2.58e-4: 258 expected, Poisson sd 16.
  const double expected_tail = 2.0 * (1.0 - phi(3.6541528853610088)) * n;
  EXPECT_NEAR(static_cast<double>(tail), expected_tail, 5.0 * std::sqrt(expected_tail));
  std::sort(v.begin(), v.end());
  double ks = 0.0;
  for (int k = 0; k < n; k += 7) {
    const double f = phi(v[k]);
    ks = std::max(ks, std::max(std::fabs(f - static_cast<double>(k) / n),
                               std::fabs(f - static_cast<double>(k + 1) / n)));
  }
  EXPECT_LT(ks, 1.63 / std::sqrt(static_cast<double>(n)));  // KS critical value at 1 %
}

TEST(NormalSampler, SameSeedSameDraws) {
  RandomEngine a(7), b(7);
  const NormalSampler n01;
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(n01(a), n01(b));
}

TEST(WrapAngle, FastPathKeepsInRangeValuesAndWrapsOthers) {
  EXPECT_EQ(wrapAngle(0.5), 0.5);
  EXPECT_EQ(wrapAngle(-M_PI), -M_PI);
  EXPECT_NEAR(wrapAngle(M_PI), -M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(3.0 * M_PI + 0.25), -M_PI + 0.25, 1e-12);
  EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2.0 * M_PI, 1e-12);
}

}  // namespace
}  // namespace pdr_localization
