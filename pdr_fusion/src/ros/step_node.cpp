#include <ros/ros.h>

#include "pdr_fusion/config_error.h"
#include "pdr_fusion/ros/step_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "step_node");
  ros::NodeHandle nh, pnh("~");
  try {
    pdr_fusion::ros_layer::StepRos node(nh, pnh);
    ros::spin();
  } catch (const pdr_fusion::ConfigError& e) {
    ROS_FATAL("step_node: invalid parameter: %s", e.what());
    return 1;
  }
  return 0;
}
