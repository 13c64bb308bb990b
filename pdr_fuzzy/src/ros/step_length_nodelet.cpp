// step_length_node as a nodelet: the same StepLengthRos as the standalone node
// (step_length_node.cpp), on the nodelet's single-threaded handles.
#include <nodelet/nodelet.h>

#include <exception>
#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "pdr_fuzzy/ros/step_length_ros.h"

namespace pdr_fuzzy {

class StepLengthNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<StepLengthRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      // Bad parameter or rule base: the manager refuses the nodelet (nodelet load fails).
      NODELET_FATAL("step_length: %s", e.what());
      throw;
    }
  }
  std::unique_ptr<StepLengthRos> impl_;
};

}  // namespace pdr_fuzzy

PLUGINLIB_EXPORT_CLASS(pdr_fuzzy::StepLengthNodelet, nodelet::Nodelet)
