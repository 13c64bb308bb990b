#include <gtest/gtest.h>

#include <cmath>

#include "pdr_fusion/dead_reckoning.h"
#include "pdr_fusion/step_length_model.h"

namespace pdr_fusion {
namespace {

TEST(StepLengthModel, HeightScaledAndFrequencyModulated) {
  StepLengthConfig c;
  c.walker_height = 1.80;
  StepLengthModel m{c};
  EXPECT_NEAR(m.length(1.8), 0.415 * 1.80, 1e-12);
  EXPECT_NEAR(m.length(1.8 * 1.21), 0.415 * 1.80 * 1.1, 1e-12);
  EXPECT_NEAR(m.length(0.01), 0.15 * 1.80, 1e-12);  // clamped
  EXPECT_NEAR(m.variance(1.8), std::pow(0.1 * 0.415 * 1.80, 2), 1e-12);
}

TEST(DeadReckoning, SquareWalkClosesAndCovarianceGrows) {
  DeadReckoning dr;
  double prev_trace = 0.0;
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < 10; ++k) {
      const auto& p = dr.addStep(side * 10 + k, 0.5, 0.01, side * M_PI / 2, 0.001);
      EXPECT_GT(p.covariance.trace(), prev_trace);
      prev_trace = p.covariance.trace();
    }
    if (side == 0) {
      EXPECT_NEAR(dr.pose().x, 5.0, 1e-12);
      EXPECT_NEAR(dr.pose().y, 0.0, 1e-12);
      // 10 steps east: var_x = 10 * 0.01, var_y = 10 * 0.25 * 0.001.
      EXPECT_NEAR(dr.pose().covariance(0, 0), 0.1, 1e-12);
      EXPECT_NEAR(dr.pose().covariance(1, 1), 0.0025, 1e-12);
    }
  }
  EXPECT_NEAR(dr.pose().x, 0.0, 1e-9);
  EXPECT_NEAR(dr.pose().y, 0.0, 1e-9);
}

}  // namespace
}  // namespace pdr_fusion
