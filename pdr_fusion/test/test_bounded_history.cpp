#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>
#include <vector>

#include "pdr_fusion/bounded_history.h"

namespace pdr_fusion {
namespace {

// The reference: the median as the step detector took it before, nth_element over a copy of a
// std::deque of the values (oldest first).
double dequeMedian(const std::deque<double>& d) {
  std::vector<double> v(d.begin(), d.end());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

TEST(BoundedHistory, MedianOfOddAndEvenCounts) {
  BoundedHistory<7> h;
  EXPECT_TRUE(std::isnan(h.median()));  // empty
  h.push(3.0);
  EXPECT_EQ(h.median(), 3.0);
  h.push(1.0);
  EXPECT_EQ(h.median(), 3.0);  // even count: the upper of the two middle values (1, 3)
  h.push(2.0);
  EXPECT_EQ(h.median(), 2.0);  // 1 2 3
  h.push(10.0);
  EXPECT_EQ(h.median(), 3.0);  // 1 2 | 3 10
  h.push(-5.0);
  EXPECT_EQ(h.median(), 2.0);  // -5 1 2 3 10
}

TEST(BoundedHistory, KeepsTheNewestValuesUpToItsBound) {
  BoundedHistory<3> h;
  EXPECT_EQ(h.capacity(), 3u);
  for (double v : {1.0, 2.0, 3.0, 4.0, 5.0}) h.push(v);
  EXPECT_TRUE(h.full());
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[0], 3.0);  // 1 and 2 dropped out, oldest first
  EXPECT_EQ(h[1], 4.0);
  EXPECT_EQ(h[2], 5.0);
  EXPECT_EQ(h.newest(), 5.0);
  EXPECT_EQ(h.median(), 4.0);
  h.popNewest();
  EXPECT_EQ(h.size(), 2u);
  EXPECT_EQ(h.newest(), 4.0);
  h.push(6.0);  // fills the freed slot again, nothing drops out
  EXPECT_EQ(h[0], 3.0);
  EXPECT_EQ(h.newest(), 6.0);
}

TEST(BoundedHistory, EveryChangeInvalidatesTheMedian) {
  BoundedHistory<5> h;
  for (double v : {1.0, 2.0, 3.0}) h.push(v);
  EXPECT_EQ(h.median(), 2.0);
  h.push(9.0);  // 1 2 3 9
  EXPECT_EQ(h.median(), 3.0);
  h.popNewest();  // 1 2 3
  EXPECT_EQ(h.median(), 2.0);
  h.popNewest();  // 1 2
  EXPECT_EQ(h.median(), 2.0);
  h.popNewest();  // 1
  EXPECT_EQ(h.median(), 1.0);
  h.clear();
  EXPECT_TRUE(h.empty());
  EXPECT_TRUE(std::isnan(h.median()));
  h.push(-4.0);
  EXPECT_EQ(h.median(), -4.0);
  // A value pushed over the oldest of a full history.
  for (double v : {7.0, 7.0, 7.0, 7.0}) h.push(v);  // -4 7 7 7 7
  EXPECT_EQ(h.median(), 7.0);
  for (double v : {-1.0, -2.0, -3.0}) h.push(v);  // 7 7 -1 -2 -3
  EXPECT_EQ(h.median(), -1.0);
}

TEST(BoundedHistory, SameAsADequeThroughPushesPopsAndWraps) {
  // Random pushes (over the bound) and pops of the newest, as the step detector's period
  // history gets them: the values and the median equal a trimmed std::deque's after each change.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::uniform_int_distribution<int> action(0, 4);
  BoundedHistory<7> h;
  std::deque<double> ref;
  for (int i = 0; i < 5000; ++i) {
    if (action(rng) == 0 && !ref.empty()) {
      h.popNewest();
      ref.pop_back();
    } else {
      // Some repeated values, so that ties occur.
      const double v = action(rng) == 1 ? 0.5 : value(rng);
      h.push(v);
      ref.push_back(v);
      if (ref.size() > 7) ref.pop_front();
    }
    ASSERT_EQ(h.size(), ref.size());
    for (std::size_t k = 0; k < ref.size(); ++k) ASSERT_EQ(h[k], ref[k]);
    if (!ref.empty()) {
      ASSERT_EQ(h.median(), dequeMedian(ref));
      ASSERT_EQ(h.newest(), ref.back());
    }
  }
}

}  // namespace
}  // namespace pdr_fusion
