#include <gtest/gtest.h>

#include <cmath>

#include "pdr_localization/dead_reckoning.h"

namespace pdr_localization {
namespace {

TEST(DeadReckoning, SquareWalkReturnsToStart) {
  DeadReckoning dr(1.0, 2.0);
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < 5; ++k) dr.update(0.7, 0.0, side * M_PI / 2, 0.0);
  }
  EXPECT_NEAR(dr.x(), 1.0, 1e-12);
  EXPECT_NEAR(dr.y(), 2.0, 1e-12);
  EXPECT_NEAR(dr.distance(), 14.0, 1e-12);
  EXPECT_EQ(dr.steps(), 20);
}

TEST(DeadReckoning, CovarianceOfOneStep) {
  // Along x: length variance on x, L^2 * heading variance on y.
  DeadReckoning dr;
  dr.update(2.0, 0.01, 0.0, 0.04);
  EXPECT_NEAR(dr.covariance()(0, 0), 0.01, 1e-15);
  EXPECT_NEAR(dr.covariance()(1, 1), 4.0 * 0.04, 1e-15);
  EXPECT_NEAR(dr.covariance()(0, 1), 0.0, 1e-15);
  // A second step along y adds the swapped terms.
  dr.update(1.0, 0.02, M_PI / 2, 0.09);
  EXPECT_NEAR(dr.covariance()(0, 0), 0.01 + 0.09, 1e-12);
  EXPECT_NEAR(dr.covariance()(1, 1), 0.16 + 0.02, 1e-12);
  // At 45 degrees the length and heading terms give a correlation.
  DeadReckoning d45;
  d45.update(1.0, 0.01, M_PI / 4, 0.01);
  EXPECT_NEAR(d45.covariance()(0, 1), 0.5 * 0.01 - 0.5 * 0.01, 1e-15);
  EXPECT_NEAR(d45.covariance()(0, 0), 0.01, 1e-15);
}

}  // namespace
}  // namespace pdr_localization
