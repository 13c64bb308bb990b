// particle_filter when its input's time goes back (rosbag play --loop, or a bag played again):
// the steps of the new pass are filtered as at the node's start (~initial_mode, the same seed), so
// the same steps give the same poses, and neither pdr/pose, pdr/path nor pdr/smoothed_path joins
// the new pass onto the end of the old one.
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Path.h>
#include <pdr_msgs/Step.h>
#include <ros/ros.h>

#include <functional>
#include <vector>

namespace {

bool waitFor(const std::function<bool()>& cond, double seconds) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < end) {
    ros::spinOnce();
    if (cond()) return true;
    ros::WallDuration(0.01).sleep();
  }
  return cond();
}

TEST(ParticleFilterNode, TimeGoingBackRestartsTheFilterAsAtTheStart) {
  ros::NodeHandle nh;
  std::vector<geometry_msgs::PoseWithCovarianceStamped> poses;
  nav_msgs::Path::ConstPtr path, smoothed;
  auto pose_sub = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "pdr/pose", 100, [&](const auto& m) { poses.push_back(*m); });
  auto path_sub = nh.subscribe<nav_msgs::Path>("pdr/path", 10, [&](const auto& m) { path = m; });
  auto smoothed_sub =
      nh.subscribe<nav_msgs::Path>("pdr/smoothed_path", 10, [&](const auto& m) { smoothed = m; });
  auto step_pub = nh.advertise<pdr_msgs::Step>("pdr/steps", 100);
  // The latched start pose (~initial_mode pose, once the map is in).
  ASSERT_TRUE(waitFor([&] { return !poses.empty() && step_pub.getNumSubscribers() > 0; }, 30))
      << "no pdr/pose from the initial mode";
  ASSERT_EQ(poses.size(), 1u);
  const geometry_msgs::PoseWithCovarianceStamped start = poses.front();
  EXPECT_NEAR(start.pose.pose.position.x, 2.0, 0.1);

  const ros::Time t0 = ros::Time::now() + ros::Duration(1.0);
  const int kSteps = 8;
  auto walk = [&] {
    for (int k = 0; k < kSteps; ++k) {
      pdr_msgs::Step s;
      s.event.header.stamp = t0 + ros::Duration(0.5 * (k + 1));
      s.event.index = k;
      s.event.period = 0.5;
      s.event.heading = 0.0;
      s.event.heading_variance = 0.001;
      s.event.heading_valid = true;
      s.length = 0.6;
      s.length_variance = 0.0025;
      step_pub.publish(s);
      ros::WallDuration(0.02).sleep();
    }
  };
  walk();
  ASSERT_TRUE(waitFor([&] { return poses.size() == 1u + kSteps; }, 10)) << poses.size();
  const std::vector<geometry_msgs::PoseWithCovarianceStamped> first(poses.begin() + 1, poses.end());
  EXPECT_NEAR(first.back().pose.pose.position.x, 2.0 + 0.6 * kSteps, 0.5);
  ASSERT_TRUE(
      waitFor([&] { return path && smoothed && smoothed->poses.size() == 1u + kSteps; }, 10));
  poses.clear();

  // The loop: the same steps with the same stamps, now before the last one.
  walk();
  ASSERT_TRUE(waitFor(
      [&] { return !poses.empty() && poses.back().header.stamp == first.back().header.stamp; }, 10))
      << poses.size() << " poses";
  waitFor([] { return false; }, 0.5);
  // One pose per step, as in the first pass...
  ASSERT_GE(poses.size(), static_cast<std::size_t>(kSteps));
  const std::size_t off = poses.size() - kSteps;
  for (int k = 0; k < kSteps; ++k) {
    const auto& again = poses[off + k];
    EXPECT_EQ(again.header.stamp, first[k].header.stamp) << k;
    EXPECT_NEAR(again.pose.pose.position.x, first[k].pose.pose.position.x, 1e-9) << k;
    EXPECT_NEAR(again.pose.pose.position.y, first[k].pose.pose.position.y, 1e-9) << k;
    EXPECT_NEAR(again.pose.covariance[0], first[k].pose.covariance[0], 1e-12) << k;
  }
  // ...after the restart's start pose, dated at the first step's beginning.
  ASSERT_EQ(poses.size(), 1u + kSteps);
  EXPECT_NEAR(poses.front().pose.pose.position.x, start.pose.pose.position.x, 1e-9);
  EXPECT_NEAR(poses.front().pose.pose.position.y, start.pose.pose.position.y, 1e-9);
  EXPECT_EQ(poses.front().header.stamp, t0);
  // The paths hold the new pass only, in stamp order.
  ASSERT_TRUE(waitFor(
      [&] {
        return path && path->poses.back().header.stamp == first.back().header.stamp &&
               path->poses.size() == 1u + kSteps;
      },
      10))
      << "pdr/path has " << path->poses.size() << " poses";
  ASSERT_TRUE(waitFor([&] { return smoothed->poses.size() == 1u + kSteps; }, 10))
      << "pdr/smoothed_path has " << smoothed->poses.size() << " poses";
  for (const nav_msgs::Path::ConstPtr& p : {path, smoothed}) {
    // (The smoothed track is dated through double seconds: to about 0.2 us at epoch stamps.)
    EXPECT_NEAR((p->poses.front().header.stamp - t0).toSec(), 0.0, 1e-6);
    for (std::size_t k = 1; k < p->poses.size(); ++k)
      EXPECT_GT(p->poses[k].header.stamp, p->poses[k - 1].header.stamp) << k;
    EXPECT_NEAR(p->poses.front().pose.position.x, 2.0, 0.3);
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_particle_filter_time_jump");
  return RUN_ALL_TESTS();
}
