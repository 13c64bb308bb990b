// rostest: attitude_node -> step_node on a synthetic walk (sensor level, forward = +x, waist).
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <pdr_msgs/StepEvent.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Float64.h>

#include <vector>

#include "synthetic_walk.h"

namespace {

struct Collector {
  std::vector<sensor_msgs::Imu> imu;
  std::vector<pdr_msgs::StepEvent> steps;
  std::vector<double> moving;
  std::vector<diagnostic_msgs::DiagnosticStatus> diag;
  std::vector<rosgraph_msgs::Log> log;
};

TEST(FusionNodes, SyntheticWalkGivesOrientationAndSteps) {
  ros::NodeHandle nh;
  Collector c;
  auto s1 = nh.subscribe<sensor_msgs::Imu>(
      "imu/data", 5000, [&](const sensor_msgs::Imu::ConstPtr& m) { c.imu.push_back(*m); });
  auto s2 = nh.subscribe<pdr_msgs::StepEvent>(
      "pdr/step_events", 100,
      [&](const pdr_msgs::StepEvent::ConstPtr& m) { c.steps.push_back(*m); });
  auto s3 = nh.subscribe<std_msgs::Float64>(
      "pdr/moving_index", 5000,
      [&](const std_msgs::Float64::ConstPtr& m) { c.moving.push_back(m->data); });
  auto s4 = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& st : m->status) c.diag.push_back(st);
      });
  auto s5 = nh.subscribe<rosgraph_msgs::Log>(
      "/rosout", 1000, [&](const rosgraph_msgs::Log::ConstPtr& m) { c.log.push_back(*m); });
  ros::Publisher pub = nh.advertise<sensor_msgs::Imu>("imu/data_raw", 5000);
  // Wait for both nodes to connect.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (
      (pub.getNumSubscribers() == 0 || s1.getNumPublishers() == 0 || s2.getNumPublishers() == 0) &&
      ros::WallTime::now() < deadline) {
    ros::WallDuration(0.1).sleep();
    ros::spinOnce();
  }
  ASSERT_GT(pub.getNumSubscribers(), 0u);

  pdr_fusion::test::WalkSpec spec;
  spec.mount = Eigen::Quaterniond::Identity();  // level, x forward
  spec.walk = 10.0;
  spec.turn_start = 4.0;
  spec.turn_angle = M_PI / 2;
  int expected = 0;
  const auto samples = pdr_fusion::test::makeWalk(spec, &expected);
  const double t0 = 1000.0;  // header stamps far from wall time: the nodes must use them
  for (const auto& x : samples) {
    sensor_msgs::Imu m;
    m.header.stamp = ros::Time(t0 + x.t);
    m.header.frame_id = "imu_link";
    m.orientation_covariance[0] = -1.0;
    m.linear_acceleration.x = x.accel.x();
    m.linear_acceleration.y = x.accel.y();
    m.linear_acceleration.z = x.accel.z();
    m.angular_velocity.x = x.gyro->x();
    m.angular_velocity.y = x.gyro->y();
    m.angular_velocity.z = x.gyro->z();
    pub.publish(m);
    ros::WallDuration(0.001).sleep();  // ~10x real time
    ros::spinOnce();
  }
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(3.0);
  while (ros::WallTime::now() < end) {
    ros::WallDuration(0.05).sleep();
    ros::spinOnce();
  }
  // imu/data: every sample after the 0.5 s initialisation, stamps preserved, quaternion unit.
  ASSERT_GT(c.imu.size(), samples.size() * 9 / 10);
  EXPECT_NEAR(c.imu.front().header.stamp.toSec(), t0 + 0.49, 0.02);
  for (const auto& m : c.imu) {
    const double n =
        std::sqrt(m.orientation.w * m.orientation.w + m.orientation.x * m.orientation.x +
                  m.orientation.y * m.orientation.y + m.orientation.z * m.orientation.z);
    ASSERT_NEAR(n, 1.0, 1e-6);
    ASSERT_GT(m.orientation_covariance[8], 0.0);
  }
  // Steps: the walk's count, stamped in the input's time base, heading turning by 90 degrees.
  EXPECT_NEAR(static_cast<int>(c.steps.size()), expected, 1);
  ASSERT_GE(c.steps.size(), 10u);
  EXPECT_GT(c.steps.front().header.stamp.toSec(), t0 + spec.stand);
  EXPECT_LT(c.steps.back().header.stamp.toSec(), t0 + spec.stand + spec.walk + 0.5);
  EXPECT_NEAR(c.steps[3].frequency, spec.step_frequency, 0.05);
  EXPECT_NEAR(c.steps[3].heading, 0.0, 0.05);
  EXPECT_NEAR(c.steps.back().heading, M_PI / 2, 0.05);
  EXPECT_TRUE(c.steps.back().heading_valid);
  EXPECT_FALSE(c.moving.empty());
  // Diagnostics from both nodes.
  bool att = false, steps = false;
  for (const auto& d : c.diag) {
    att = att || d.name.find("attitude_node: attitude") != std::string::npos;
    steps = steps || d.name.find("step_node: steps") != std::string::npos;
  }
  EXPECT_TRUE(att);
  EXPECT_TRUE(steps);
  // The stamps (1000 s) are far behind the wall clock this test runs on: the attitude node says
  // so, and what to do, once (throttled), and counts them in its diagnostics.
  int clock_warnings = 0;
  for (const auto& l : c.log) {
    if (l.name != "/attitude_node" || l.msg.find("imu/data_raw is stamped") == std::string::npos)
      continue;
    ++clock_warnings;
    EXPECT_EQ(l.level, rosgraph_msgs::Log::WARN);
    EXPECT_NE(l.msg.find("behind ROS time (wall clock)"), std::string::npos) << l.msg;
    EXPECT_NE(l.msg.find("rosbag play --clock"), std::string::npos) << l.msg;
  }
  EXPECT_EQ(clock_warnings, 1);
  // Every sample is off the clock: in each report the count equals the samples received.
  int reports = 0;
  for (const auto& d : c.diag) {
    if (d.name.find("attitude_node: attitude") == std::string::npos) continue;
    std::string counted, received;
    for (const auto& kv : d.values) {
      if (kv.key == "samples stamped more than 10 s from ROS time") counted = kv.value;
      if (kv.key == "samples received") received = kv.value;
    }
    if (received.empty() || received == "0") continue;
    ++reports;
    EXPECT_EQ(counted, received);
  }
  EXPECT_GT(reports, 0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_fusion_nodes");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
