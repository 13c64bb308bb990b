#include <ros/ros.h>

#include "pdr_localization/ros/floor_tracker_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "floor_tracker");
  // The handles outlive the try (as in the other nodes: ROS_FATAL needs roscpp up).
  ros::NodeHandle nh, pnh("~");
  try {
    pdr_localization::FloorTrackerRos node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("floor_tracker: %s", e.what());
    return 1;
  }
  return 0;
}
