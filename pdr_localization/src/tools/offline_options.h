// pdr_offline's command line: the options read and checked (parseOptions), and the runner's
// configuration and map built from them (configure). The usage text is pdr_offline's --help.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "pdr_driver/command_line.h"
#include "pdr_driver/recording_options.h"
#include "pdr_localization/offline/offline_runner.h"

namespace pdr_localization {
namespace offline_tool {

// pdr_offline's usage, the CSV options included.
std::string offlineUsage();

// The command line, read and checked.
struct Options {
  std::string input, format, out_dir, placement = "waist", calibration, method, map_path;
  std::string recognised;  // what identified a phone app's export when --format was left out
  std::string imu_topic = "imu/data_raw", mag_topic = "imu/mag", pressure_topic = "imu/pressure";
  pdr_driver::RecordingCommandLine reading;  // the format's options (CSV, byte log, ...)
  std::string step_model, rule_base;         // model: default by placement (below)
  double height = 0.0;
  double step_constant = 0.0;  // 0: the model's default
  std::string building;
  bool placement_given = false;
  bool use_mag = false, write_bag = true, flatten_alpha = false, mag_initial_yaw = false;
  bool smooth = false;
  std::string waypoints_path;  // --waypoints FILE (t,x,y); empty: the recording's own, if any
  bool no_waypoints = false;   // --no-waypoints: neither read nor scored
  bool barometer = false;      // floors from the pressure (launch's barometer:=true)
  std::string map_switch = "redraw";  // particle_filter ~map_switch
  double climb_length_sigma = -1.0;   // particle_filter ~climb_length_sigma; < 0: its default
  double mag_gain = -1.0;
  // --mag-hard-iron none|walk (empty: not given, none): walk fits the recording's own hard-iron
  // offset in a pass over it first and takes it from every field reading of the run.
  std::string mag_hard_iron;
  // --mag-offset X,Y,Z [uT]: a hard-iron offset known beforehand (the phone's, from an earlier
  // walk's --mag-hard-iron walk) taken from every reading instead of the walk's own fit.
  std::vector<double> mag_offset;  // [uT] --mag-offset, or --mag-offset-file's
  std::string mag_offset_file, mag_offset_out;
  std::size_t mag_offset_keep = 0;  // --mag-offset-keep; 0: the default (3)
  double mag_prior_time = -1.0;     // --mag-prior-time; < 0: the pipeline's default
  std::vector<double> heading_prior;
  std::vector<double> mag_observation;  // north yaw, sigma
  double wall_crossing = 0.0, unknown_depth_sigma = 0.0;
  long floor = 0, particles = -1, seed = 0;
  std::vector<double> floor_bounds{0.0, 2.0}, initial;
  std::vector<double> initial_cov;  // --initial-cov XX,YY[,AA]; empty: InitialPose's defaults
  bool start_at_waypoint = false;   // --start-at-waypoint: `initial` from the first surveyed point
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  bool forward_auto = false;
};

// Reads and checks the arguments; exits 2 with a message on a bad one, 1 when --building's file
// cannot be read.
Options parseOptions(pdr_driver::CommandLine& cli);

// The runner's configuration and the map, from the options; exits 2 on a bad option value,
// 1 when the map or the calibration cannot be loaded.
offline::OfflineConfig configure(const Options& o, pdr_driver::CommandLine& cli,
                                 std::shared_ptr<const OccupancyGrid>* map);

}  // namespace offline_tool
}  // namespace pdr_localization
