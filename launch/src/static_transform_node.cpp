// static_transform: publishes one fixed transform on /tf_static, e.g. base_link -> imu_link from
// the sensor's mounting (Debian ships no tf2_ros static_transform_publisher binary).
// Parameters: ~parent_frame, ~child_frame (strings, required), ~x ~y ~z [m], ~roll ~pitch ~yaw
// [rad] (doubles, default 0): the child frame's pose in the parent frame, yaw-pitch-roll (Z-Y-X).
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cmath>

#include "pdr_driver/ros/params.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "static_transform");
  ros::NodeHandle pnh("~");
  geometry_msgs::TransformStamped t;
  try {  // a frame given as a number ('_parent_frame:=5') is a wrong type, not a missing one
    t.header.frame_id = pdr_driver::param(pnh, "parent_frame", std::string());
    t.child_frame_id = pdr_driver::param(pnh, "child_frame", std::string());
  } catch (const pdr_driver::ParamError& e) {
    ROS_FATAL("static_transform: %s (a frame name)", e.what());
    return 1;
  }
  if (t.header.frame_id.empty() || t.child_frame_id.empty()) {
    ROS_FATAL("static_transform: parameters %s and %s are required (non-empty frame names)",
              pnh.resolveName("parent_frame").c_str(), pnh.resolveName("child_frame").c_str());
    return 1;
  }
  double v[6] = {0, 0, 0, 0, 0, 0};
  const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int i = 0; i < 6; ++i) {
    try {
      v[i] = pdr_driver::param(pnh, names[i], 0.0);
    } catch (const pdr_driver::ParamError& e) {
      ROS_FATAL("static_transform: %s", e.what());
      return 1;
    }
    if (!std::isfinite(v[i])) {
      ROS_FATAL("static_transform: parameter %s = %f must be finite",
                pnh.resolveName(names[i]).c_str(), v[i]);
      return 1;
    }
  }
  t.header.stamp = ros::Time::now();
  t.transform.translation.x = v[0];
  t.transform.translation.y = v[1];
  t.transform.translation.z = v[2];
  tf2::Quaternion q;
  q.setRPY(v[3], v[4], v[5]);
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  tf2_ros::StaticTransformBroadcaster broadcaster;
  broadcaster.sendTransform(t);
  ros::spin();
  return 0;
}
