#include <ros/ros.h>

#include "pdr_localization/ros/dead_reckoning_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "dead_reckoning");
  try {
    pdr_localization::DeadReckoningRos node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("dead_reckoning: %s", e.what());
    return 1;
  }
  return 0;
}
