#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "pdr_fuzzy/membership_function.h"

using pdr_fuzzy::MembershipFunction;

TEST(MembershipFunction, TriangleValues) {
  const auto t = MembershipFunction::triangle(1.0, 2.0, 4.0);
  EXPECT_DOUBLE_EQ(t(0.5), 0.0);
  EXPECT_DOUBLE_EQ(t(1.0), 0.0);
  EXPECT_DOUBLE_EQ(t(1.5), 0.5);
  EXPECT_DOUBLE_EQ(t(2.0), 1.0);
  EXPECT_DOUBLE_EQ(t(3.0), 0.5);
  EXPECT_DOUBLE_EQ(t(4.0), 0.0);
  EXPECT_DOUBLE_EQ(t.centre(), 2.0);
}

TEST(MembershipFunction, ShoulderTriangleIsOneAtItsVertex) {
  const auto left = MembershipFunction::triangle(0.0, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(left(0.0), 1.0);
  EXPECT_DOUBLE_EQ(left(0.5), 0.75);
  const auto right = MembershipFunction::triangle(0.0, 2.0, 2.0);
  EXPECT_DOUBLE_EQ(right(2.0), 1.0);
  EXPECT_DOUBLE_EQ(right(1.0), 0.5);
}

TEST(MembershipFunction, TrapezoidValues) {
  const auto t = MembershipFunction::trapezoid(0.0, 1.0, 2.0, 4.0);
  EXPECT_DOUBLE_EQ(t(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(t(0.25), 0.25);
  EXPECT_DOUBLE_EQ(t(1.0), 1.0);
  EXPECT_DOUBLE_EQ(t(2.0), 1.0);
  EXPECT_DOUBLE_EQ(t(3.0), 0.5);
  EXPECT_DOUBLE_EQ(t(4.0), 0.0);
  EXPECT_DOUBLE_EQ(t.centre(), 1.5);
  const auto shoulder = MembershipFunction::trapezoid(0.0, 0.0, 1.0, 2.0);
  EXPECT_DOUBLE_EQ(shoulder(0.0), 1.0);
}

TEST(MembershipFunction, GaussianValues) {
  const auto g = MembershipFunction::gaussian(1.0, 0.5);
  EXPECT_DOUBLE_EQ(g(1.0), 1.0);
  EXPECT_NEAR(g(1.5), std::exp(-0.5), 1e-15);
  EXPECT_NEAR(g(0.0), std::exp(-2.0), 1e-15);
  // covers() where the value is >= 1e-6: |x - mean| <= sigma sqrt(2 ln 1e6) = 2.628 here.
  EXPECT_TRUE(g.covers(1.0 + 2.62));
  EXPECT_FALSE(g.covers(1.0 + 2.64));
  EXPECT_NEAR(g.supportHigh(), 1.0 + 0.5 * std::sqrt(2.0 * std::log(1e6)), 1e-12);
}

TEST(MembershipFunction, ClippedPieceAndBreakpoints) {
  const auto t = MembershipFunction::triangle(0.0, 1.0, 3.0);
  double v, s;
  t.clippedPiece(0.25, 0.5, &v, &s);
  EXPECT_DOUBLE_EQ(v, 0.25);
  EXPECT_DOUBLE_EQ(s, 1.0);
  t.clippedPiece(1.0, 0.5, &v, &s);  // clipped plateau
  EXPECT_DOUBLE_EQ(v, 0.5);
  EXPECT_DOUBLE_EQ(s, 0.0);
  t.clippedPiece(2.5, 0.5, &v, &s);
  EXPECT_DOUBLE_EQ(v, 0.25);
  EXPECT_DOUBLE_EQ(s, -0.5);
  double b[6];
  const int n = t.clippedBreakpoints(0.5, b);
  ASSERT_EQ(n, 5);  // 0, 1, 3 and the crossings 0.5 and 2
  EXPECT_DOUBLE_EQ(b[3], 0.5);
  EXPECT_DOUBLE_EQ(b[4], 2.0);
}

TEST(MembershipFunction, TranslateMovesTheCentre) {
  auto t = MembershipFunction::trapezoid(0.0, 1.0, 2.0, 3.0);
  t.translate(0.5);
  EXPECT_DOUBLE_EQ(t.centre(), 2.0);
  EXPECT_DOUBLE_EQ(t(0.5), 0.0);
  auto g = MembershipFunction::gaussian(1.0, 0.2);
  g.translate(-0.5);
  EXPECT_DOUBLE_EQ(g.centre(), 0.5);
  EXPECT_DOUBLE_EQ(g.parameters()[1], 0.2);
}

TEST(MembershipFunction, ValidateRejectsBadParameters) {
  EXPECT_THROW(MembershipFunction::triangle(1.0, 0.5, 2.0).validate(), std::invalid_argument);
  EXPECT_THROW(MembershipFunction::triangle(1.0, 1.0, 1.0).validate(), std::invalid_argument);
  EXPECT_THROW(MembershipFunction::trapezoid(0.0, 2.0, 1.0, 3.0).validate(), std::invalid_argument);
  EXPECT_THROW(MembershipFunction::gaussian(0.0, 0.0).validate(), std::invalid_argument);
  EXPECT_THROW(MembershipFunction::triangle(-INFINITY, 0.0, 1.0).validate(), std::invalid_argument);
  EXPECT_NO_THROW(MembershipFunction::trapezoid(0.0, 0.0, 1.0, 1.0).validate());
}
