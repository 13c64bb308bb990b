// step_length_node: pdr/step_events -> pdr/steps (see README.md, "step_length_node").
#include <ros/ros.h>

#include <cstdio>

#include "pdr_fuzzy/ros/step_length_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "step_length");
  // The handles outlive the try: the last one's destruction shuts roscpp down, after which
  // ROS_FATAL prints nothing (as in pdr_localization's node mains).
  ros::NodeHandle nh, pnh("~");
  try {
    pdr_fuzzy::StepLengthRos node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    // Also on stderr: the node stops before rosconsole would flush a fatal line.
    std::fprintf(stderr, "step_length: %s\n", e.what());
    ROS_FATAL("step_length: %s", e.what());
    return 1;
  }
  return 0;
}
