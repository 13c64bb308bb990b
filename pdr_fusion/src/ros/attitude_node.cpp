#include <ros/ros.h>

#include <exception>

#include "pdr_fusion/ros/attitude_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "attitude_node");
  // The handles outlive the try: the last one's destruction shuts roscpp down, after which
  // ROS_FATAL prints nothing.
  ros::NodeHandle nh, pnh("~");
  try {
    pdr_fusion::ros_layer::AttitudeRos node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {  // ConfigError, pdr_driver::ParamError
    ROS_FATAL("attitude_node: %s", e.what());
    return 1;
  }
  return 0;
}
