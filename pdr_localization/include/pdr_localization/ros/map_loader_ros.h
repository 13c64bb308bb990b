// map_loader node: a map_server YAML or an OctoMap floor, published latched; diagnostics name the
// file, the floor, the size and the resolution, and warn after a floor switch that failed.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <std_msgs/Int32.h>

#include <memory>
#include <string>
#include <vector>

#include "pdr_driver/ros/diagnostics_updater.h"
#include "pdr_localization/occupancy_grid.h"

namespace pdr_localization {

// Loads a map file for ROS: a map_server YAML, or floor `floor` of an OctoMap whose floors are
// [bounds[k], bounds[k+1]). Throws pdr_driver::ParamError / io::MapError with the parameter or file
// named. flatten_alpha: composite transparent pixels over white first (io::LoadOptions).
OccupancyGrid loadMapForRos(const std::string& map_file, const std::vector<double>& floor_bounds,
                            int floor, bool flatten_alpha);
// Reads ~floor_bounds (list of heights [m], ascending, >= 2 entries; default [0, 2]).
std::vector<double> readFloorBounds(const ros::NodeHandle& pnh);

class MapLoaderRos {
 public:
  MapLoaderRos(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws on bad parameters / files

 private:
  void publish();
  void floorCallback(const std_msgs::Int32& msg);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, pnh_;
  ros::Publisher map_pub_, metadata_pub_;
  ros::Subscriber floor_sub_;
  std::string map_file_, frame_id_;
  std::vector<double> floor_bounds_;
  int floor_ = 0;
  bool flatten_alpha_ = false;
  OccupancyGrid grid_;
  std::unique_ptr<pdr_driver::DiagnosticsUpdater> updater_;  // also after time went back
  ros::Timer diag_timer_;
  long floor_switches_ = 0, floor_switch_failures_ = 0;
  std::string last_failure_;  // why the last failed floor switch failed
};

}  // namespace pdr_localization
