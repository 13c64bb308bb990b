// The attitude and step nodes as nodelets: each wraps the same ROS class as its standalone node
// (attitude_node.cpp, step_node.cpp), on the nodelet's single-threaded handles, so inside one
// manager the samples are handed over as shared pointers without serialisation.
#include <nodelet/nodelet.h>

#include <exception>
#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "pdr_fusion/ros/attitude_ros.h"
#include "pdr_fusion/ros/step_ros.h"

namespace pdr_fusion {

class AttitudeNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<ros_layer::AttitudeRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {  // ConfigError, pdr_driver::ParamError
      // The manager refuses the nodelet (nodelet load then fails) instead of running without it.
      NODELET_FATAL("attitude: %s", e.what());
      throw;
    }
  }
  std::unique_ptr<ros_layer::AttitudeRos> impl_;
};

class StepNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<ros_layer::StepRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {  // ConfigError, pdr_driver::ParamError
      NODELET_FATAL("steps: %s", e.what());
      throw;
    }
  }
  std::unique_ptr<ros_layer::StepRos> impl_;
};

}  // namespace pdr_fusion

PLUGINLIB_EXPORT_CLASS(pdr_fusion::AttitudeNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(pdr_fusion::StepNodelet, nodelet::Nodelet)
