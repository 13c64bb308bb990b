#include <gtest/gtest.h>

#include "pdr_fuzzy/ros/conversions.h"

TEST(Conversions, StepEventToFeaturesAndBack) {
  pdr_msgs::StepEvent e;
  e.header.stamp = ros::Time(12.5);
  e.header.frame_id = "imu_link";
  e.index = 7;
  e.period = 0.55;
  e.frequency = 1.0 / 0.55;
  e.frequency_variance = 0.01;
  e.strength = 0.83;
  e.strength_variance = 0.02;
  e.vertical_p2p = 4.2;
  e.heading = -1.2;
  e.heading_variance = 0.003;
  e.heading_valid = true;
  e.length_onboard = 0.61;
  const pdr_fuzzy::StepFeatures f = pdr_fuzzy::fromMsg(e);
  EXPECT_DOUBLE_EQ(f.frequency, e.frequency);
  EXPECT_DOUBLE_EQ(f.period, 0.55);
  EXPECT_DOUBLE_EQ(f.strength, 0.83);
  EXPECT_DOUBLE_EQ(f.vertical_p2p, 4.2);
  EXPECT_DOUBLE_EQ(f.frequency_variance, 0.01);
  EXPECT_DOUBLE_EQ(f.strength_variance, 0.02);
  pdr_fuzzy::StepLengthEstimate est;
  est.length = 0.64;
  est.variance = 0.0025;
  est.valid = true;
  const pdr_msgs::Step s = pdr_fuzzy::toMsg(e, est);
  EXPECT_DOUBLE_EQ(s.length, 0.64);
  EXPECT_DOUBLE_EQ(s.length_variance, 0.0025);
  // The event is carried unchanged.
  EXPECT_EQ(s.event.header.stamp, e.header.stamp);
  EXPECT_EQ(s.event.header.frame_id, "imu_link");
  EXPECT_EQ(s.event.index, 7u);
  EXPECT_DOUBLE_EQ(s.event.heading, -1.2);
  EXPECT_DOUBLE_EQ(s.event.heading_variance, 0.003);
  EXPECT_TRUE(s.event.heading_valid);
  EXPECT_DOUBLE_EQ(s.event.length_onboard, 0.61);
}
