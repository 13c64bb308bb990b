#include <gtest/gtest.h>

#include <cmath>

#include "pdr_sim/route.h"

namespace pdr_sim {
namespace {

TEST(Route, LineLengthPositionAndHeading) {
  Route r;
  r.addLine({1.0, 2.0}, {4.0, 6.0});  // 3-4-5 triangle
  EXPECT_DOUBLE_EQ(r.length(), 5.0);
  EXPECT_TRUE(r.position(2.5).isApprox(Eigen::Vector2d(2.5, 4.0)));
  EXPECT_NEAR(r.heading(1.0), std::atan2(4.0, 3.0), 1e-12);
  // Clamped outside [0, length].
  EXPECT_TRUE(r.position(-1.0).isApprox(Eigen::Vector2d(1.0, 2.0)));
  EXPECT_TRUE(r.position(99.0).isApprox(Eigen::Vector2d(4.0, 6.0)));
}

TEST(Route, LeftQuarterArcEndsWhereGeometrySays) {
  Route r;
  r.addLine({0.0, 0.0}, {2.0, 0.0});
  r.addArc(1.0, M_PI / 2.0);  // centre (2, 1): ends at (3, 1) heading north
  EXPECT_NEAR(r.length(), 2.0 + M_PI / 2.0, 1e-12);
  EXPECT_LT((r.end() - Eigen::Vector2d(3.0, 1.0)).norm(), 1e-12);
  EXPECT_NEAR(r.endHeading(), M_PI / 2.0, 1e-12);
  // Half way round the arc: 45 degrees, on the circle.
  const Eigen::Vector2d mid = r.position(2.0 + M_PI / 4.0);
  EXPECT_NEAR((mid - Eigen::Vector2d(2.0, 1.0)).norm(), 1.0, 1e-12);
  EXPECT_NEAR(r.heading(2.0 + M_PI / 4.0), M_PI / 4.0, 1e-12);
}

TEST(Route, RightArcTurnsClockwise) {
  Route r;
  r.addLine({0.0, 0.0}, {0.0, 1.0});  // north
  r.addArc(2.0, -M_PI / 2.0);         // centre (2, 1): ends at (2, 3) heading east
  EXPECT_LT((r.end() - Eigen::Vector2d(2.0, 3.0)).norm(), 1e-12);
  EXPECT_NEAR(r.endHeading(), 0.0, 1e-12);
}

TEST(Route, LinesContinueFromTheEnd) {
  Route r;
  r.addLine({0.0, 0.0}, {1.0, 0.0});
  r.addLine({5.0, 5.0}, {1.0, 3.0});  // `from` ignored: continues from (1, 0)
  EXPECT_DOUBLE_EQ(r.length(), 4.0);
  EXPECT_NEAR(r.heading(2.0), M_PI / 2.0, 1e-12);
}

TEST(Route, AngleDiffWrapsToHalfOpenInterval) {
  EXPECT_NEAR(angleDiff(0.1, -0.1), 0.2, 1e-12);
  EXPECT_NEAR(angleDiff(M_PI - 0.1, -M_PI + 0.1), -0.2, 1e-12);
  EXPECT_NEAR(angleDiff(3.0 * M_PI, 0.0), M_PI, 1e-12);
}

}  // namespace
}  // namespace pdr_sim
