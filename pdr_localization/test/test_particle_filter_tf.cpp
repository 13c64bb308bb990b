// rostest: a consumer looking up tf map -> base_link at a pdr/pose's stamp (rviz, a planner) gets
// that pose. map -> odom is dated transform_tolerance ahead (as amcl dates it); on its own, a
// lookup at the step's stamp interpolates between the map -> odom before it and this step's, and
// so carries part of the old correction. The walk: initialpose, 4 steps east, a second
// initialpose 8 m further dated 0.2 s before the next step (its map -> odom, a tolerance ahead,
// lies after that step's stamp), 3 more steps; the steps are stamped in the past, as live, and
// the tf timer runs (tf_rate 20).
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <pdr_msgs/Step.h>
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>

#include "ros_wait.h"

namespace {

using pdr_localization::testing::FilterInputs;
using pdr_localization::testing::waitFor;

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

struct Pose2 {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

// parent -> child at `t` as a consumer gets it; false when tf cannot give it.
bool lookup(const tf2_ros::Buffer& buffer, const std::string& parent, const std::string& child,
            const ros::Time& t, Pose2* out) {
  try {
    const auto tr = buffer.lookupTransform(parent, child, t);
    out->x = tr.transform.translation.x;
    out->y = tr.transform.translation.y;
    out->yaw = yawOf(tr.transform.rotation);
    return true;
  } catch (const tf2::TransformException&) {
    return false;
  }
}

// a * b (2-D).
Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, a.yaw + b.yaw};
}

TEST(ParticleFilterTf, MapToBaseLinkAtThePoseStampIsThePose) {
  ros::NodeHandle nh;
  ASSERT_TRUE(ros::topic::waitForMessage<nav_msgs::OccupancyGrid>("map", nh, ros::Duration(20)))
      << "no latched map from map_loader";
  std::map<ros::Time, geometry_msgs::PoseWithCovarianceStamped> poses;  // by stamp
  auto pose_sub = nh.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "pdr/pose", 100, [&](const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
        poses[m->header.stamp] = *m;
      });
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  FilterInputs inputs(nh);  // the steps go to the filter and to dead_reckoning
  ASSERT_TRUE(inputs.ready(2, 20)) << "the filter has no map or is not subscribed";

  const double tolerance = 0.25;  // the launch file's transform_tolerance
  const ros::Time t0 = ros::Time::now() - ros::Duration(4.0);  // stamps in the past, as live
  const auto initialPose = [&](const ros::Time& stamp, double x) {
    inputs.initialPose(stamp, x);
    ASSERT_TRUE(waitFor([&] { return poses.count(stamp) > 0; }, 10)) << "no pose after initialpose";
  };
  int checked = 0;
  // One step east stamped `stamp`; then map -> base_link at the pose's stamp against the pose.
  const auto step = [&](const ros::Time& stamp, int index) {
    pdr_msgs::Step s;
    s.event.header.stamp = stamp;
    s.event.index = index;
    s.event.period = 0.5;
    s.event.heading = 0.0;
    s.event.heading_variance = 0.001;
    s.event.heading_valid = true;
    s.length = 0.5;
    s.length_variance = 0.0025;
    inputs.step_pub.publish(s);
    ASSERT_TRUE(waitFor([&] { return poses.count(stamp) > 0; }, 10))
        << "no pose for step " << index;
    const auto& p = poses[stamp].pose.pose;
    // The step's tf has arrived once map -> odom at its own date (a tolerance after the stamp)
    // composed with odom -> base_link at the stamp is this pose (true with or without the fix).
    ASSERT_TRUE(waitFor(
        [&] {
          Pose2 map_odom, odom_base;
          if (!lookup(buffer, "map", "odom", stamp + ros::Duration(tolerance), &map_odom) ||
              !lookup(buffer, "odom", "base_link", stamp, &odom_base)) {
            return false;
          }
          const Pose2 ahead = compose(map_odom, odom_base);
          return std::abs(ahead.x - p.position.x) < 1e-6 && std::abs(ahead.y - p.position.y) < 1e-6;
        },
        10))
        << "step " << index << ": the step's map -> odom never arrived";
    // What a consumer asks for: map -> base_link at the pose's stamp.
    Pose2 at;
    ASSERT_TRUE(lookup(buffer, "map", "base_link", stamp, &at)) << "step " << index;
    EXPECT_NEAR(at.x, p.position.x, 1e-6) << "step " << index;
    EXPECT_NEAR(at.y, p.position.y, 1e-6) << "step " << index;
    EXPECT_NEAR(std::remainder(at.yaw - yawOf(p.orientation), 2.0 * M_PI), 0.0, 1e-6)
        << "step " << index;
    ++checked;
  };

  initialPose(t0, 2.0);
  for (int k = 0; k < 4; ++k) step(t0 + ros::Duration(0.5 * (k + 1)), k);
  // The walker is put 8 m further east: map -> odom changes by 8 m at once.
  initialPose(t0 + ros::Duration(2.3), 12.0);
  for (int k = 4; k < 7; ++k) step(t0 + ros::Duration(0.5 * (k + 1)), k);
  EXPECT_EQ(checked, 7);
  // The last pose is about 1.5 m east of the second initialpose.
  EXPECT_NEAR(poses.rbegin()->second.pose.pose.position.x, 13.5, 0.5);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_particle_filter_tf");
  return RUN_ALL_TESTS();
}
