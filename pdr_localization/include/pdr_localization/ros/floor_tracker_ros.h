// floor_tracker node: imu/pressure (sensor_msgs/FluidPressure) -> the floor the walker is on
// (FloorTracker), published latched on `floor` (std_msgs/Int32) at the start and at every change,
// which map_loader and particle_filter follow. Diagnostics: floor, altitude, changes, samples
// rejected.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <sensor_msgs/FluidPressure.h>

#include <memory>

#include "pdr_driver/ros/diagnostics_updater.h"
#include "pdr_localization/floor_tracker.h"

namespace pdr_localization {

// Reads ~floor_bounds, ~floor and the FloorTrackerConfig ranges (floorTrackerRanges()) with
// pdr_driver/ros/params.h's checks; throws ParamError naming the parameter.
FloorTrackerConfig readFloorTrackerConfig(const ros::NodeHandle& pnh);

class FloorTrackerRos {
 public:
  FloorTrackerRos(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws on bad parameters

 private:
  void pressureCallback(const sensor_msgs::FluidPressure& msg);
  void publishFloor();
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, pnh_;
  FloorTracker tracker_;
  ros::Publisher floor_pub_;
  ros::Subscriber pressure_sub_;
  std::unique_ptr<pdr_driver::DiagnosticsUpdater> updater_;
  ros::Timer diag_timer_;
  int published_floor_ = -1;
};

}  // namespace pdr_localization
