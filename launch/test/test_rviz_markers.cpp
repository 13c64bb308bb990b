// rostest: rviz_markers marks each step at the filter's pose after it with its length, keeps at
// most ~max_markers (2 here) steps, starts afresh when the steps' time goes back, and publishes
// the IMU's tilt without its yaw; it and static_transform stop naming a parameter of the wrong
// type.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <pdr_msgs/Step.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <string>
#include <vector>

namespace {

template <typename F>
void spinUntil(F done, double seconds) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (!done() && ros::WallTime::now() < end) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
}

TEST(RvizMarkers, StepsAtThePoseAndTiltWithoutYaw) {
  ros::NodeHandle nh;
  std::vector<visualization_msgs::MarkerArray> arrays;
  std::vector<geometry_msgs::PoseStamped> tilts;
  auto s1 = nh.subscribe<visualization_msgs::MarkerArray>(
      "pdr/step_markers", 10,
      [&](const visualization_msgs::MarkerArray::ConstPtr& m) { arrays.push_back(*m); });
  auto s2 = nh.subscribe<geometry_msgs::PoseStamped>(
      "pdr/imu_tilt", 10,
      [&](const geometry_msgs::PoseStamped::ConstPtr& m) { tilts.push_back(*m); });
  auto steps = nh.advertise<pdr_msgs::Step>("pdr/steps", 10);
  auto poses = nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("pdr/pose", 10);
  auto imu = nh.advertise<sensor_msgs::Imu>("imu/data", 10);
  spinUntil(
      [&] {
        return steps.getNumSubscribers() && poses.getNumSubscribers() && imu.getNumSubscribers() &&
               s1.getNumPublishers() && s2.getNumPublishers();
      },
      20.0);
  ASSERT_GT(poses.getNumSubscribers(), 0u);

  const double lengths[] = {0.72, 0.65, 0.81};
  for (int k = 0; k < 3; ++k) {
    pdr_msgs::Step s;
    s.event.header.stamp = ros::Time(10.0 + k);
    s.length = lengths[k];
    steps.publish(s);
    ros::WallDuration(0.05).sleep();
    geometry_msgs::PoseWithCovarianceStamped p;
    p.header.stamp = ros::Time(10.0 + k);
    p.header.frame_id = "map";
    p.pose.pose.position.x = 1.0 + k;
    p.pose.pose.position.y = 2.0;
    p.pose.pose.orientation.w = 1.0;
    poses.publish(p);
    spinUntil([&] { return arrays.size() == static_cast<std::size_t>(k + 1); }, 5.0);
  }
  ASSERT_EQ(arrays.size(), 3u);
  const auto& first = arrays[0].markers;
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].header.frame_id, "map");
  EXPECT_DOUBLE_EQ(first[0].pose.position.x, 1.0);
  EXPECT_EQ(first[1].text, "0.72 m");
  // The third step deletes the first (max_markers = 2).
  const auto& third = arrays[2].markers;
  ASSERT_EQ(third.size(), 4u);
  EXPECT_EQ(third[1].text, "0.81 m");
  EXPECT_DOUBLE_EQ(third[0].pose.position.x, 3.0);
  EXPECT_EQ(third[2].action, visualization_msgs::Marker::DELETE);
  EXPECT_EQ(third[2].id, 0);

  const double roll = 0.1, pitch = -0.2, yaw = 1.0;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  sensor_msgs::Imu m;
  m.header.stamp = ros::Time(12.5);
  m.orientation.w = q.w();
  m.orientation.x = q.x();
  m.orientation.y = q.y();
  m.orientation.z = q.z();
  imu.publish(m);
  spinUntil([&] { return !tilts.empty(); }, 5.0);
  ASSERT_FALSE(tilts.empty());
  const auto& o = tilts[0].pose.orientation;
  const Eigen::Matrix3d r = Eigen::Quaterniond(o.w, o.x, o.y, o.z).toRotationMatrix();
  EXPECT_EQ(tilts[0].header.frame_id, "base_link");
  EXPECT_NEAR(std::atan2(r(1, 0), r(0, 0)), 0.0, 1e-9);   // yaw removed
  EXPECT_NEAR(std::atan2(r(2, 1), r(2, 2)), roll, 1e-9);  // roll kept
  EXPECT_NEAR(std::asin(-r(2, 0)), pitch, 1e-9);          // pitch kept

  // Time going back (a bag that loops): every marker deleted, then the new pass from id 0.
  pdr_msgs::Step again;
  again.event.header.stamp = ros::Time(10.0);
  again.length = 0.7;
  steps.publish(again);
  ros::WallDuration(0.05).sleep();
  geometry_msgs::PoseWithCovarianceStamped p;
  p.header.stamp = ros::Time(10.0);
  p.header.frame_id = "map";
  p.pose.pose.position.x = 1.0;
  p.pose.pose.orientation.w = 1.0;
  poses.publish(p);
  spinUntil([&] { return arrays.size() >= 5u; }, 5.0);
  ASSERT_EQ(arrays.size(), 5u);
  ASSERT_EQ(arrays[3].markers.size(), 1u);
  EXPECT_EQ(arrays[3].markers[0].action, visualization_msgs::Marker::DELETEALL);
  const auto& restarted = arrays[4].markers;
  ASSERT_EQ(restarted.size(), 2u);  // a dot and its length, nothing to delete yet
  EXPECT_EQ(restarted[0].id, 0);
  EXPECT_EQ(restarted[1].text, "0.70 m");
}

// The helper nodes started by themselves with a parameter of the wrong type: each stops with
// status 1 naming it (roscpp's NodeHandle::param would have taken the default).
TEST(HelperNodes, WrongTypedParametersStopThem) {
  struct Case {
    std::string cmd, expect;
  };
  const Case cases[] = {
      {RVIZ_MARKERS_EXE " __name:=bad_markers _max_markers:=lots",
       "parameter /bad_markers/max_markers has the wrong type"},
      {STATIC_TRANSFORM_EXE " __name:=bad_tf _parent_frame:=a _child_frame:=b _yaw:=north",
       "parameter /bad_tf/yaw has the wrong type"},
  };
  for (const Case& c : cases) {
    FILE* pipe = popen(("timeout 30 " + c.cmd + " 2>&1").c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string out;
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe)) out += buf;
    const int status = pclose(pipe);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << c.cmd << ": " << out;
    EXPECT_NE(out.find(c.expect), std::string::npos) << c.cmd << ": " << out;
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_rviz_markers");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
