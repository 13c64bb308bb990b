// A sensor_msgs/Imu as the pipeline takes it, one conversion for attitude_node, pdr_offline's bag
// input and the tuning tool's recordings (offline equals live depends on their being the same).
// The magnetometer comes separately (imu/mag, paired by stamp).
#pragma once

#include <sensor_msgs/Imu.h>

#include "pdr_fusion/fusion_pipeline.h"

namespace pdr_fusion {
namespace ros_layer {

// REP-145 / sensor_msgs: a covariance starting with -1 means "this field is not provided", so
// such a message gives an accelerometer-only sample.
inline ImuSample toImuSample(const sensor_msgs::Imu& msg) {
  ImuSample s;
  s.t = msg.header.stamp.toSec();
  s.accel = Eigen::Vector3d(msg.linear_acceleration.x, msg.linear_acceleration.y,
                            msg.linear_acceleration.z);
  if (msg.angular_velocity_covariance[0] != -1.0) {
    s.gyro =
        Eigen::Vector3d(msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z);
  }
  return s;
}

}  // namespace ros_layer
}  // namespace pdr_fusion
