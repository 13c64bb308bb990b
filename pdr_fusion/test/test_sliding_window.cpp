#include <gtest/gtest.h>

#include <deque>

#include "pdr_fusion/sliding_window.h"

namespace pdr_fusion {
namespace {

TEST(SlidingWindow, KeepsTheOrderThroughWrapsAndGrowth) {
  // A window that slides (pop and push, so the ring wraps) and then widens (so it grows while
  // wrapped) must hold exactly what a deque holds.
  SlidingWindow<int> w;
  std::deque<int> ref;
  int next = 0;
  auto check = [&] {
    ASSERT_EQ(w.size(), ref.size());
    ASSERT_EQ(w.empty(), ref.empty());
    if (!ref.empty()) {
      ASSERT_EQ(w.front(), ref.front());
    }
  };
  for (std::size_t width : {10u, 50u, 63u, 64u, 65u, 200u, 5u, 300u}) {
    for (int i = 0; i < 500; ++i) {
      w.pushBack(next);
      ref.push_back(next++);
      while (ref.size() > width) {
        w.popFront();
        ref.pop_front();
      }
      check();
    }
  }
  // Emptied in order.
  while (!ref.empty()) {
    ASSERT_EQ(w.front(), ref.front());
    w.popFront();
    ref.pop_front();
  }
  EXPECT_TRUE(w.empty());
  w.clear();
  w.pushBack(7);
  EXPECT_EQ(w.front(), 7);
  EXPECT_EQ(w.size(), 1u);
}

}  // namespace
}  // namespace pdr_fusion
