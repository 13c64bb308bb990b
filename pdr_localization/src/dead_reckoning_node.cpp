#include <ros/ros.h>

#include "pdr_localization/ros/dead_reckoning_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "dead_reckoning");
  // The handles outlive the try: the last one's destruction shuts roscpp down, after which
  // ROS_FATAL prints nothing (a bad parameter would stop the node without a word).
  ros::NodeHandle nh, pnh("~");
  try {
    pdr_localization::DeadReckoningRos node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("dead_reckoning: %s", e.what());
    return 1;
  }
  return 0;
}
