// StepTrail: steps marked at the first pose at or after them, the newest `capacity` kept (the
// whole walk a late rviz sees), everything cleared when the steps' time goes back.
#include <gtest/gtest.h>

#include <stdexcept>

#include "pdr_launch/step_trail.h"

namespace {

using pdr_launch::StepTrail;
using pdr_launch::TrailPose;

TrailPose poseAt(double stamp, double x) {
  TrailPose p;
  p.stamp = stamp;
  p.frame = "map";
  p.x = x;
  p.y = 2.0;
  return p;
}

TEST(StepTrail, CapacityOutsideItsRangeIsRefused) {
  EXPECT_THROW(StepTrail{0}, std::invalid_argument);
  EXPECT_THROW(StepTrail{StepTrail::kMaxCapacity + 1}, std::invalid_argument);
  EXPECT_NO_THROW(StepTrail{1});
  EXPECT_NO_THROW(StepTrail{StepTrail::kMaxCapacity});
}

TEST(StepTrail, StepsWaitForThePoseAfterThem) {
  StepTrail trail(10);
  EXPECT_FALSE(trail.addStep(10.0, 0.72));
  EXPECT_FALSE(trail.addStep(11.0, 0.65));
  EXPECT_EQ(trail.addPose(poseAt(9.5, 0.0)), 0u);  // older than both steps
  EXPECT_TRUE(trail.marks().empty());
  EXPECT_EQ(trail.addPose(poseAt(10.0, 1.0)), 1u);  // the same stamp marks it
  EXPECT_EQ(trail.addPose(poseAt(11.2, 2.0)), 1u);
  ASSERT_EQ(trail.marks().size(), 2u);
  EXPECT_EQ(trail.marks()[0].id, 0);
  EXPECT_DOUBLE_EQ(trail.marks()[0].length, 0.72);
  EXPECT_DOUBLE_EQ(trail.marks()[0].pose.x, 1.0);
  EXPECT_EQ(trail.marks()[0].pose.frame, "map");
  EXPECT_EQ(trail.marks()[1].id, 1);
  EXPECT_DOUBLE_EQ(trail.marks()[1].length, 0.65);
  EXPECT_DOUBLE_EQ(trail.marks()[1].pose.x, 2.0);
  EXPECT_DOUBLE_EQ(trail.marks()[1].pose.stamp, 11.2);
}

TEST(StepTrail, KeepsTheNewestCapacitySteps) {
  StepTrail trail(2);
  for (int k = 0; k < 5; ++k) {
    trail.addStep(10.0 + k, 0.5 + 0.1 * k);
    EXPECT_EQ(trail.addPose(poseAt(10.0 + k, k)), 1u);
  }
  ASSERT_EQ(trail.marks().size(), 2u);
  EXPECT_EQ(trail.marks()[0].id, 3);
  EXPECT_DOUBLE_EQ(trail.marks()[0].pose.x, 3.0);
  EXPECT_EQ(trail.marks()[1].id, 4);
  EXPECT_DOUBLE_EQ(trail.marks()[1].length, 0.9);
}

TEST(StepTrail, TimeGoingBackClearsEverything) {
  StepTrail trail(10);
  trail.addStep(10.0, 0.7);
  trail.addPose(poseAt(10.0, 1.0));
  trail.addStep(11.0, 0.8);  // waiting when time goes back
  EXPECT_TRUE(trail.addStep(5.0, 0.6));
  EXPECT_TRUE(trail.marks().empty());
  // The old pass's waiting step is gone: a pose at 11 marks only the new pass's step, as id 0.
  EXPECT_EQ(trail.addPose(poseAt(11.0, 3.0)), 1u);
  ASSERT_EQ(trail.marks().size(), 1u);
  EXPECT_EQ(trail.marks()[0].id, 0);
  EXPECT_DOUBLE_EQ(trail.marks()[0].length, 0.6);
}

TEST(StepTrail, WaitingStepsAreBounded) {
  StepTrail trail(StepTrail::kMaxCapacity);
  const std::size_t n = StepTrail::kMaxPending + 50;
  // Step k is k mm long, so the marks tell which steps were kept.
  for (std::size_t k = 0; k < n; ++k) trail.addStep(static_cast<double>(k), 0.001 * k);
  EXPECT_EQ(trail.addPose(poseAt(1e6, 0.0)), StepTrail::kMaxPending);
  ASSERT_EQ(trail.marks().size(), StepTrail::kMaxPending);
  // The oldest waiting steps were the ones dropped: the first kept is step 50.
  EXPECT_DOUBLE_EQ(trail.marks().front().length, 0.050);
  EXPECT_DOUBLE_EQ(trail.marks().back().length, 0.001 * (n - 1));
}

}  // namespace
