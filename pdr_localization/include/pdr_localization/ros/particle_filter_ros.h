// particle_filter node: the map-constrained step particle filter with amcl's interface.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <pdr_msgs/Step.h>
#include <ros/ros.h>
#include <sensor_msgs/FluidPressure.h>
#include <std_msgs/Int32.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <set>
#include <string>

#include "pdr_driver/ros/diagnostics_updater.h"
#include "pdr_localization/climb_detector.h"
#include "pdr_localization/dead_reckoning.h"
#include "pdr_localization/map_switch.h"
#include "pdr_localization/particle_filter.h"
#include "pdr_localization/ros/smoothed_path_ros.h"
#include "pdr_localization/ros/step_refusals.h"

namespace pdr_localization {

// Everything the node reads from its private parameters, validated once.
struct ParticleFilterNodeConfig {
  ParticleFilterConfig filter;
  StepMotionConfig motion;
  WallMapConfig walls;
  std::string map_file;  // empty: subscribe to `map`
  std::vector<double> floor_bounds{0.0, 2.0};
  int floor = 0;
  bool flatten_alpha = false;
  // No base frame: map -> odom comes from the steps, not from a tf lookup of odom -> base.
  std::string global_frame = "map", odom_frame = "odom";
  double transform_tolerance = 0.1;   // [s]
  double tf_rate = 10.0;              // [Hz], 0 = only at steps
  bool unknown_heading = false;       // initialpose: ignore its yaw, spread headings
  std::string initial_mode = "wait";  // wait | pose | position | global
  // ~map_switch: what a new map (floor) does to a running filter (map_switch.h)
  MapSwitchMode map_switch = MapSwitchMode::kRedraw;
  double initial_x = 0.0, initial_y = 0.0, initial_yaw = 0.0;                  // [m], [rad]
  double initial_cov_xx = 0.25, initial_cov_yy = 0.25, initial_cov_aa = 0.07;  // amcl's defaults
  int seed = 0;
  int max_path_length = 100000;  // poses kept in pdr/path (and pdr/smoothed_path)
  // ~smooth: the lineage kept (filter.keep_lineage) and pdr/smoothed_path published.
  bool smooth = false;
  double smooth_period = 5.0;  // [s] of step time, [0, 86400]
  double smooth_idle = 1.0;    // [s] wall time, [0, 3600]
  // ~barometer: imu/pressure read for the steps on stairs (climb_detector.h; ~climb_window,
  // ~climb_rate_threshold, ~climb_length_sigma, ~air_temperature), as pdr_offline --barometer.
  bool barometer = false;
  ClimbConfig climb;
  static ParticleFilterNodeConfig fromParams(
      const ros::NodeHandle& pnh);  // throws pdr_driver::ParamError
};

class ParticleFilterRos {
 public:
  ParticleFilterRos(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws on bad params / map

 private:
  void setMap(const OccupancyGrid& grid);
  void mapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void floorCallback(const std_msgs::Int32& msg);
  void stepCallback(const pdr_msgs::Step& msg);
  void pressureCallback(const sensor_msgs::FluidPressure& msg);
  void initialPoseCallback(const geometry_msgs::PoseWithCovarianceStamped& msg);
  bool globalLocalization(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  // A fresh filter over walls_ with the configured seed (not initialised).
  void newFilter();
  // Initialises the filter as ~initial_mode says (nothing for wait), publishing at `stamp`.
  void applyInitialMode(const ros::Time& stamp);
  void publishEstimate(const ros::Time& stamp);
  // The date of an estimate that changed between steps (global_localization, a new map): just
  // after the last estimate published, whose stamp tf already holds with the old map -> odom (a
  // tf2 buffer keeps the first transform at a stamp and drops any other as TF_REPEATED_DATA);
  // the last step's stamp (or now, before any step) when nothing was published yet.
  ros::Time betweenSteps() const;
  // After a (re)initialisation: the estimate, and the smoothed track restarted.
  void publishInitialised(const ros::Time& stamp);
  // map -> odom dated stamp + ~transform_tolerance (amcl's date: a lookup at "now" does not
  // extrapolate), and 1 ns after the newest stamp sent when that is later, so the newest
  // map -> odom is always this estimate (a lookup at ros::Time(0) gets it); with at_stamp also
  // dated stamp itself, so that a lookup at a pose's stamp gets this correction exactly instead of
  // interpolating from the previous one. A stamp already sent (within a tf2 buffer's cache time)
  // is not sent again, and one more than the cache time before the newest sent is not sent at all
  // (a listener would drop either: TF_REPEATED_DATA, TF_OLD_DATA); both are counted. ROS time
  // going back forgets the stamps sent (a listener on that clock clears its buffer then).
  void publishTransform(const ros::Time& stamp, bool at_stamp);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, pnh_;
  ParticleFilterNodeConfig config_;
  ros::Subscriber step_sub_, map_sub_, initialpose_sub_, floor_sub_, pressure_sub_;
  ros::Publisher pose_pub_, cloud_pub_, path_pub_;
  ros::ServiceServer global_srv_;
  ros::Timer tf_timer_, diag_timer_;
  tf2_ros::TransformBroadcaster tf_;
  std::unique_ptr<pdr_driver::DiagnosticsUpdater> updater_;  // also after time went back
  std::shared_ptr<WallMap> walls_;                           // of the map in use
  std::unique_ptr<ParticleFilter> filter_;
  std::unique_ptr<SmoothedPathRos> smoothed_;  // with ~smooth
  DeadReckoning odom_;  // base_link in odom, as the dead_reckoning node integrates it
  std::unique_ptr<ClimbDetector> climb_;  // with ~barometer
  nav_msgs::Path path_;
  bool have_transform_ = false;
  double map_odom_x_ = 0.0, map_odom_y_ = 0.0, map_odom_yaw_ = 0.0;
  ros::Time last_stamp_;
  ros::Time last_published_;       // the newest estimate's stamp, this pass (zero: none yet)
  std::set<ros::Time> tf_stamps_;  // map -> odom stamps sent, the cache time back, this clock
  ros::Time last_now_;             // ROS time at the last map -> odom sent
  long tf_stamps_refused_ = 0;     // transforms not sent: their stamp was already sent
  long tf_stamps_too_old_ = 0;     // ... or older than a listener keeps
  long tf_clock_resets_ = 0;       // ROS time went back: the stamps sent were forgotten
  long steps_ignored_ = 0;         // steps before a map or an initial pose
  StepRefusals steps_refused_{"particle_filter"};  // steps that cannot be integrated
  long initialpose_rejected_ = 0;
  long time_resets_ = 0;
  // The map in use as received: the same map delivered again (a latched topic can arrive twice:
  // locally and through the master's update inside a nodelet manager, or as roscpp's latched copy
  // and then the queued message when the subscriber connects while it is still queued) is
  // ignored, instead of restarting the filter around its estimate.
  nav_msgs::OccupancyGrid::ConstPtr map_msg_;
  long duplicate_maps_ = 0;
};

}  // namespace pdr_localization
