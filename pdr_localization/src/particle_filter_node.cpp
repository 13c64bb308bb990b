#include <ros/ros.h>

#include "pdr_localization/ros/particle_filter_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "particle_filter");
  try {
    pdr_localization::ParticleFilterRos node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("particle_filter: %s", e.what());
    return 1;
  }
  return 0;
}
