// map_loader, dead_reckoning and particle_filter as nodelets: each wraps the same ROS class as its
// standalone node (src/*_node.cpp), on the nodelet's single-threaded handles.
#include <nodelet/nodelet.h>

#include <exception>
#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "pdr_localization/ros/dead_reckoning_ros.h"
#include "pdr_localization/ros/map_loader_ros.h"
#include "pdr_localization/ros/particle_filter_ros.h"

namespace pdr_localization {

// Builds the node class in onInit; a bad parameter or map makes the manager refuse the nodelet
// (nodelet load fails) with the message, as the node would exit with it.
template <typename Impl>
class NodeletOf : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      impl_ = std::make_unique<Impl>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s: %s", getName().c_str(), e.what());
      throw;
    }
  }
  std::unique_ptr<Impl> impl_;
};

class MapLoaderNodelet : public NodeletOf<MapLoaderRos> {};
class DeadReckoningNodelet : public NodeletOf<DeadReckoningRos> {};
class ParticleFilterNodelet : public NodeletOf<ParticleFilterRos> {};

}  // namespace pdr_localization

PLUGINLIB_EXPORT_CLASS(pdr_localization::MapLoaderNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(pdr_localization::DeadReckoningNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(pdr_localization::ParticleFilterNodelet, nodelet::Nodelet)
