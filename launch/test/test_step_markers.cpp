// StepMarkers: the pdr/step_markers messages of rviz_markers. Each message is applied to a model
// of rviz's marker display (ADD replaces the marker of its namespace and id, DELETE removes it,
// DELETEALL removes all): a display that had every message shows a dot and a length at every
// kept step, one that had only the last (the latched copy a late rviz gets) every kept dot and
// the newest latched_labels lengths. A message grows by one point (3 float64, 24 bytes) per
// step; the sizes at 500 and 2000 steps are printed.
#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <utility>

#include "pdr_launch/step_markers.h"
#include "pdr_launch/step_trail.h"

namespace {

using pdr_launch::StepMarkers;
using pdr_launch::StepTrail;
using pdr_launch::TrailPose;
using visualization_msgs::Marker;
using visualization_msgs::MarkerArray;

struct Display {
  std::map<std::pair<std::string, int>, Marker> shown;
  void apply(const MarkerArray& a) {
    for (const Marker& m : a.markers) {
      if (m.action == Marker::DELETEALL) {
        shown.clear();
      } else if (m.action == Marker::DELETE) {
        shown.erase({m.ns, m.id});
      } else {
        ASSERT_EQ(m.action, Marker::ADD);
        shown[{m.ns, m.id}] = m;
      }
    }
  }
  std::size_t count(const std::string& ns) const {
    std::size_t n = 0;
    for (const auto& kv : shown) n += kv.first.first == ns;
    return n;
  }
};

// The walk: step k (from 0) of length 0.50 + 0.01 (k mod 40) m at x = k, marked at its pose.
struct Walk {
  StepTrail trail;
  StepMarkers markers;
  int steps = 0;
  Walk(std::size_t capacity, std::size_t latched) : trail(capacity), markers(latched) {}
  MarkerArray step(const std::string& frame = "map") {
    const double t = 100.0 + 0.5 * steps;
    trail.addStep(t, length(steps));
    TrailPose p;
    p.stamp = t;
    p.frame = frame;
    p.x = steps;
    p.y = 2.0;
    ++steps;
    EXPECT_EQ(trail.addPose(p), 1u);
    return markers.update(trail.marks());
  }
  static double length(int k) { return 0.50 + 0.01 * (k % 40); }
};

std::string text(double length) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", length);
  return buf;
}

// The dots shown are the kept steps, oldest first.
void expectDots(const Display& d, int first, int last) {
  ASSERT_EQ(d.count("steps"), 1u);
  const Marker& dots = d.shown.at({"steps", 0});
  EXPECT_EQ(dots.type, Marker::SPHERE_LIST);
  EXPECT_EQ(dots.header.frame_id, "map");
  EXPECT_TRUE(dots.colors.empty());  // one colour: the marker's
  EXPECT_GT(dots.color.a, 0.0f);
  ASSERT_EQ(dots.points.size(), static_cast<std::size_t>(last - first + 1));
  for (int k = first; k <= last; ++k) {
    EXPECT_DOUBLE_EQ(dots.points[k - first].x, k);
    EXPECT_DOUBLE_EQ(dots.points[k - first].y, 2.0);
  }
}

// Exactly the labels of steps first..last, each its step's length above its dot.
void expectLabels(const Display& d, int first, int last) {
  EXPECT_EQ(d.count("step_lengths"), static_cast<std::size_t>(last - first + 1));
  for (int k = first; k <= last; ++k) {
    const auto it = d.shown.find({"step_lengths", k});
    ASSERT_NE(it, d.shown.end()) << "no label for step " << k;
    EXPECT_EQ(it->second.type, Marker::TEXT_VIEW_FACING);
    EXPECT_EQ(it->second.text, text(Walk::length(k)));
    EXPECT_DOUBLE_EQ(it->second.pose.position.x, k);
    EXPECT_GT(it->second.pose.position.z, 0.0);
  }
}

TEST(StepMarkers, FirstMessageClearsThenADotListAndTheLength) {
  Walk w(10, 3);
  const MarkerArray m = w.step();
  ASSERT_EQ(m.markers.size(), 3u);
  EXPECT_EQ(m.markers[0].action, Marker::DELETEALL);
  EXPECT_EQ(m.markers[1].type, Marker::SPHERE_LIST);
  EXPECT_EQ(m.markers[1].ns, "steps");
  EXPECT_EQ(m.markers[1].points.size(), 1u);
  EXPECT_EQ(m.markers[2].text, "0.50 m");
  // The next message replaces the list and adds the new length only: no DELETEALL.
  const MarkerArray next = w.step();
  ASSERT_EQ(next.markers.size(), 3u);  // the list, the two lengths (both among the newest 3)
  EXPECT_EQ(next.markers[0].type, Marker::SPHERE_LIST);
  EXPECT_EQ(next.markers[0].points.size(), 2u);
}

TEST(StepMarkers, FromTheStartEveryKeptStepLateTheDotsAndTheNewestLengths) {
  Walk w(20, 5);  // keeps 20 steps, repeats the newest 5 lengths
  Display live, late;
  MarkerArray last;
  for (int k = 0; k < 57; ++k) {
    last = w.step();
    live.apply(last);
    // The display from the start: at every step every kept step's dot and length, nothing else.
    const int first = std::max(0, k - 19);
    expectDots(live, first, k);
    expectLabels(live, first, k);
    ASSERT_FALSE(::testing::Test::HasFailure()) << "after step " << k;
  }
  late.apply(last);
  expectDots(late, 37, 56);
  expectLabels(late, 52, 56);
  // Past the first steps a message holds the list, the newest 5 lengths and one DELETE (the
  // length of the step that left the trail).
  EXPECT_EQ(last.markers.size(), 7u);
}

TEST(StepMarkers, NoLatchedLabelsStillShowsEveryLengthLive) {
  Walk w(4, 0);
  Display live;
  MarkerArray last;
  for (int k = 0; k < 9; ++k) live.apply(last = w.step());
  expectDots(live, 5, 8);
  expectLabels(live, 5, 8);
  Display late;
  late.apply(last);
  expectDots(late, 5, 8);
  EXPECT_EQ(late.count("step_lengths"), 1u);  // the new step's length only
}

TEST(StepMarkers, ClearIsADeleteAllAloneAndTheNextPassStartsWithoutOne) {
  Walk w(10, 3);
  for (int k = 0; k < 4; ++k) w.step();
  const MarkerArray cleared = w.markers.clear();
  ASSERT_EQ(cleared.markers.size(), 1u);
  EXPECT_EQ(cleared.markers[0].action, Marker::DELETEALL);
  // The trail restarts (time went back): ids from 0 again, every kept length sent.
  Walk again(10, 3);
  again.markers.clear();
  Display live;
  live.apply(cleared);
  MarkerArray m;
  for (int k = 0; k < 5; ++k) {
    live.apply(m = again.step());
    for (const Marker& x : m.markers) EXPECT_NE(x.action, Marker::DELETEALL);
  }
  expectDots(live, 0, 4);
  expectLabels(live, 0, 4);
}

TEST(StepMarkers, AListPerFrameAndTheUnusedOneDeleted) {
  Walk w(3, 3);
  Display live;
  live.apply(w.step("odom"));
  live.apply(w.step("map"));
  EXPECT_EQ(live.count("steps"), 2u);
  EXPECT_EQ(live.shown.at({"steps", 0}).header.frame_id, "odom");
  EXPECT_EQ(live.shown.at({"steps", 1}).header.frame_id, "map");
  live.apply(w.step("map"));
  live.apply(w.step("map"));  // the odom step left the trail
  expectDots(live, 1, 3);
  expectLabels(live, 1, 3);
}

// The serialized size of the message at each step: one point more per step, then constant once
// the trail is full. Printed at 500 steps (the default ~max_markers) and at 2000 (the most).
TEST(StepMarkers, AStepAddsOnePointToTheMessage) {
  for (const std::size_t capacity : {std::size_t{500}, StepTrail::kMaxCapacity}) {
    Walk w(capacity, 10);
    uint32_t previous = 0, at_capacity = 0, full = 0;
    for (std::size_t k = 0; k < capacity + 5; ++k) {
      const MarkerArray m = w.step();
      const uint32_t size = ros::serialization::serializationLength(m);
      // Past the first 10 steps (every message then repeats 10 lengths of the same width) and
      // until the trail is full, each step adds its dot: one geometry_msgs/Point.
      if (k > 10 && k < capacity) {
        ASSERT_EQ(size - previous, 24u) << "step " << k;
      }
      if (k + 1 == capacity) at_capacity = size;
      // Full: the oldest dot goes as the newest comes, and the oldest length is deleted.
      if (k >= capacity) {
        ASSERT_EQ(m.markers.back().action, Marker::ADD);
        ASSERT_EQ(m.markers[1].action, Marker::DELETE) << "step " << k;
        EXPECT_EQ(m.markers[1].ns, "step_lengths");
        EXPECT_EQ(m.markers[1].id, static_cast<int>(k - capacity));
        if (k > capacity) {
          ASSERT_EQ(size, previous) << "step " << k;
        }
        full = size;
      }
      previous = size;
    }
    std::printf(
        "[ FIGURE ] pdr/step_markers with ~max_markers %zu, ~latched_labels 10: %u bytes per "
        "message at %zu steps, %u once full\n",
        capacity, at_capacity, capacity, full);
  }
}

}  // namespace
