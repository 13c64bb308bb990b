// ImuMagSync and MagBuffer: the stamp rule (the newest field at or before a sample, at most
// max_age older) whatever order the topics arrive in. No ROS master needed.
#include <gtest/gtest.h>

#include <vector>

#include "pdr_fusion/ros/imu_mag_sync.h"

namespace pdr_fusion {
namespace ros_layer {
namespace {

sensor_msgs::Imu::ConstPtr imuAt(double t) {
  sensor_msgs::Imu::Ptr m(new sensor_msgs::Imu);
  m->header.stamp = ros::Time(t);
  return m;
}

// A field whose x component is its stamp, so a pairing shows which field a sample got.
sensor_msgs::MagneticField::ConstPtr magAt(double t) {
  sensor_msgs::MagneticField::Ptr m(new sensor_msgs::MagneticField);
  m->header.stamp = ros::Time(t);
  m->magnetic_field.x = t;
  return m;
}

struct Paired {
  double t;
  double mag_t;  // -1: none
};

struct Recorder {
  std::vector<Paired> got;
  ImuMagSync sync{
      [this](const sensor_msgs::Imu::ConstPtr& m, const std::optional<Eigen::Vector3d>& f) {
        got.push_back({m->header.stamp.toSec(), f ? f->x() : -1.0});
      }};
};

TEST(ImuMagSync, PairsByStampWhicheverTopicComesFirst) {
  // Fields at 10 + 0.02 k, samples at 10 + 0.01 k: sample j takes the field at or before it.
  for (bool fields_first : {true, false}) {
    Recorder r;
    r.sync.addMag(magAt(10.0));  // the stream is known to exist
    std::vector<double> imu_t, mag_t;
    for (int k = 1; k < 50; ++k) mag_t.push_back(10.0 + 0.02 * k);
    for (int j = 0; j < 100; ++j) imu_t.push_back(10.0 + 0.01 * j);
    if (fields_first) {
      for (double t : mag_t) r.sync.addMag(magAt(t));
      for (double t : imu_t) r.sync.addImu(imuAt(t));
    } else {
      // Samples run ahead (as imu/data does before its fields): they wait.
      for (std::size_t j = 0; j < imu_t.size(); ++j) {
        r.sync.addImu(imuAt(imu_t[j]));
        if (j % 2 == 1 && j / 2 < mag_t.size()) r.sync.addMag(magAt(mag_t[j / 2]));
      }
    }
    ASSERT_GE(r.got.size(), 95u) << (fields_first ? "fields first" : "samples first");
    for (std::size_t j = 0; j < r.got.size(); ++j) {
      EXPECT_NEAR(r.got[j].t, imu_t[j], 1e-9);
      // The field at or before: 10 + 0.02 floor(j / 2).
      EXPECT_NEAR(r.got[j].mag_t, 10.0 + 0.02 * static_cast<int>(j / 2), 1e-9) << "sample " << j;
    }
  }
}

TEST(ImuMagSync, NoLatencyWithoutAMagnetometerAndReleasesWhenTheFieldStops) {
  Recorder r;
  r.sync.addImu(imuAt(1.0));
  ASSERT_EQ(r.got.size(), 1u);  // no field ever received: at once
  EXPECT_EQ(r.got[0].mag_t, -1.0);
  r.sync.addMag(magAt(1.0));
  // The field stops after 1.0: a sample waits until the samples are more than 0.1 s past it,
  // then goes on with the last field while that is at most 0.1 s older, then without one.
  r.sync.addImu(imuAt(1.05));
  EXPECT_EQ(r.got.size(), 1u);
  EXPECT_EQ(r.sync.held(), 1u);
  r.sync.addImu(imuAt(1.10));
  r.sync.addImu(imuAt(1.16));
  ASSERT_EQ(r.got.size(), 2u);
  EXPECT_NEAR(r.got[1].mag_t, 1.0, 1e-9);
  r.sync.addImu(imuAt(1.30));
  ASSERT_EQ(r.got.size(), 4u);
  EXPECT_NEAR(r.got[2].mag_t, 1.0, 1e-9);  // 1.10: 0.1 s old
  EXPECT_EQ(r.got[3].mag_t, -1.0);         // 1.16: too old
  // Time going backwards: what is held goes out first, in order.
  // The new one has a field stamped after it (the old time line's) and none before: none.
  r.sync.addImu(imuAt(0.5));
  ASSERT_EQ(r.got.size(), 6u);
  EXPECT_NEAR(r.got[4].t, 1.30, 1e-9);
  EXPECT_NEAR(r.got[5].t, 0.5, 1e-9);
  EXPECT_EQ(r.got[5].mag_t, -1.0);
}

TEST(MagBuffer, ReadAheadGivesTheSameRule) {
  MagBuffer b(0.1, 0);
  for (int k = 0; k < 10; ++k) b.add(magAt(1.0 + 0.05 * k));
  EXPECT_FALSE(b.at(ros::Time(0.99)));
  EXPECT_NEAR(b.at(ros::Time(1.0))->x(), 1.0, 1e-9);
  EXPECT_NEAR(b.at(ros::Time(1.12))->x(), 1.10, 1e-9);
  EXPECT_NEAR(b.at(ros::Time(1.15))->x(), 1.15, 1e-9);
  EXPECT_NEAR(b.at(ros::Time(1.54))->x(), 1.45, 1e-9);
  EXPECT_FALSE(b.at(ros::Time(1.56)));  // 0.11 s after the last field
}

}  // namespace
}  // namespace ros_layer
}  // namespace pdr_fusion
