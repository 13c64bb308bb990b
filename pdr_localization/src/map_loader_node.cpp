#include <ros/ros.h>

#include "pdr_localization/ros/map_loader_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "map_loader");
  try {
    pdr_localization::MapLoaderRos node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("map_loader: %s", e.what());
    return 1;
  }
  return 0;
}
