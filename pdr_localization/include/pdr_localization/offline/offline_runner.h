// The offline runner's processing: the live pipeline's cores chained in one process, sample by
// sample, exactly as the nodes chain them through their topics (so that the offline result equals
// the live one on the same input and seed):
//   attitude_node   FusionPipeline::process(raw)        -> imu/data (orientation, calibrated
//                                                          accel, bias-free gyro, yaw variance)
//   step_node       FusionPipeline::processOriented      -> pdr/step_events
//   step_length     pdr_fuzzy::StepLengthEstimator       -> pdr/steps
//   particle_filter ParticleFilter (map, seed) + DeadReckoning (odom) -> pdr/pose, tf
// Each hop reproduces what the message in between carries (the attitude node's yaw variance of
// 1e6 without a gyroscope, the step node's frequency and strength variances, stamps rounded to
// ROS time's nanoseconds). Without a map there is no filter and the pose is dead reckoning.
// ROS-free (std + Eigen + the other packages' cores). Units: SI, time [s] in the input's base,
// angles [rad] ENU yaw.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pdr_fusion/fusion_pipeline.h"
#include "pdr_fuzzy/step_length_estimator.h"
#include "pdr_localization/climb_detector.h"
#include "pdr_localization/dead_reckoning.h"
#include "pdr_localization/floor_tracker.h"
#include "pdr_localization/map_switch.h"
#include "pdr_localization/occupancy_grid.h"
#include "pdr_localization/particle_filter.h"
#include "pdr_localization/smoothed_track.h"
#include "pdr_localization/wall_map.h"

namespace pdr_localization {
namespace offline {

// Where the walker starts. Without a position the filter starts uniformly over free space; without
// a yaw the start heading is unknown (offsets spread over the circle).
struct InitialPose {
  bool has_position = false;
  double x = 0.0, y = 0.0;  // [m] map frame
  bool has_yaw = false;
  double yaw = 0.0;                                    // [rad] map frame
  double cov_xx = 0.25, cov_yy = 0.25, cov_aa = 0.07;  // amcl's (and the node's) defaults
};

struct OfflineConfig {
  pdr_fusion::PipelineConfig pipeline;      // attitude_node's and step_node's parameters
  double heading_invalid_variance = 1e5;    // step_node ~heading_invalid_variance [rad^2]
  pdr_fuzzy::StepLengthConfig step_length;  // step_length_node's parameters
  ParticleFilterConfig filter;              // particle_filter's parameters
  StepMotionConfig motion;
  WallMapConfig walls;
  InitialPose initial;
  std::uint64_t seed = 0;  // particle_filter ~seed
  int floor = 0;           // the map's floor (--floor; poses.csv's floor column)
  // Floors from a barometer (pdr_offline --barometer), as the floor_tracker node and the
  // particle_filter node's floor callback do it live: pressures (addPressure) go through a
  // FloorTracker with this configuration (start_floor: the map's floor); a new floor's map comes
  // from floor_map and replaces the filter's by switchMap(map_switch). No value: one floor.
  std::optional<FloorTrackerConfig> floor_tracker;
  // With floor_tracker: the steps on stairs (climb_detector.h), as the particle_filter node with
  // ~barometer: the pressures also go through a ClimbDetector, and the filter takes each step as
  // ClimbDetector::apply gives it.
  ClimbConfig climb;
  std::function<std::shared_ptr<const OccupancyGrid>(int floor)> floor_map;
  MapSwitchMode map_switch = MapSwitchMode::kRedraw;  // particle_filter ~map_switch
};

// One step as published on pdr/steps.
struct OfflineStep {
  double t = 0.0;  // [s] the step event's stamp (ROS-time rounded)
  std::uint32_t index = 0;
  double period = 0.0, frequency = 0.0, frequency_variance = 0.0;
  double strength = 0.0, strength_variance = 0.0, vertical_p2p = 0.0;
  double heading = 0.0, heading_variance = 0.0;
  bool heading_valid = false;
  double field_yaw = std::numeric_limits<double>::quiet_NaN();  // [rad] NaN: field_valid false
  double length = 0.0, length_variance = 0.0;

  // What the particle filter and dead reckoning take of it (particle_filter's step callback).
  StepInput filterInput() const {
    StepInput in;
    in.t = t;
    in.length = length;
    in.length_variance = length_variance;
    in.heading = heading;
    in.heading_variance = heading_variance;
    in.mag_yaw = field_yaw;
    return in;
  }
};

// The estimate after a step (the filter's with a map, dead reckoning without).
struct OfflinePose {
  double t = 0.0;
  double x = 0.0, y = 0.0, yaw = 0.0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of (x, y, yaw)
  int floor = 0;  // the floor whose map the filter uses (the start floor without a barometer)
};

struct OfflineCounters {
  std::uint64_t samples = 0;           // fed to the attitude stage
  std::uint64_t oriented_samples = 0;  // published by it (initialised)
  std::uint64_t step_events = 0;
  std::uint64_t steps = 0;                 // with a length
  std::uint64_t steps_without_length = 0;  // invalid features or no rule fired: dropped, as live
  std::uint64_t pressures = 0;             // fed to the floor tracker
  std::uint64_t floor_changes = 0;         // maps switched
};

// ROS time's rounding of a stamp in seconds (ros::Time(t).toSec()), so offline stamps equal the
// live messages' stamps.
double rosTimeRound(double t);

class OfflineRunner {
 public:
  // `map`: nullptr = no map (dead reckoning only). Throws pdr_fusion::ConfigError,
  // std::invalid_argument or pdr_fuzzy::RuleBaseError on bad configuration.
  OfflineRunner(const OfflineConfig& config, std::shared_ptr<const OccupancyGrid> map);

  // One raw sample (imu/data_raw). Called for each step published: `on_step`.
  void addSample(const pdr_fusion::ImuSample& sample);
  // One static pressure [Pa] stamped t (imu/pressure), in time order with the samples. Throws
  // std::logic_error without config.floor_tracker, std::runtime_error when the new floor's map
  // cannot be had. Called on a floor change: `on_floor` (the time, the new floor, its map).
  void addPressure(double t, double pressure);
  std::function<void(double, int, const OccupancyGrid&)> on_floor;
  int floor() const { return pose_.floor; }
  const FloorTracker* floorTracker() const { return floor_tracker_.get(); }
  const ClimbDetector* climbDetector() const { return climb_.get(); }  // with floor_tracker
  // End of the input: the steps the step stage still holds (the first steps of a walking bout
  // that began just before the end) go through as well. A live node has no end of input.
  void finish();
  // One oriented sample as the attitude stage produced it (for callers who want imu/data).
  std::function<void(const pdr_fusion::PipelineOutput&)> on_oriented;
  std::function<void(const OfflineStep&, const OfflinePose&)> on_step;

  bool hasFilter() const { return filter_ != nullptr; }
  const ParticleFilter* filter() const { return filter_.get(); }
  // Dead reckoning in the odom frame, as the dead_reckoning node integrates it (heading source's
  // frame, from (0, 0)).
  const DeadReckoning& odometry() const { return odom_; }
  // Dead reckoning in the map frame: from the initial position, headings rotated by the initial
  // yaw (0 when unknown).
  Eigen::Vector2d deadReckoningInMap() const;
  const OfflinePose& pose() const { return pose_; }
  const std::vector<OfflineStep>& steps() const { return steps_; }
  const OfflineCounters& counters() const { return counters_; }
  const pdr_fusion::FusionPipeline& attitudeStage() const { return attitude_; }
  const pdr_fusion::FusionPipeline& stepStage() const { return step_stage_; }
  const pdr_fuzzy::StepLengthEstimator& stepLength() const { return *length_; }
  const OfflineConfig& config() const { return config_; }
  // With a filter and config.filter.keep_lineage: the filter's track smoothed over the input so
  // far (ParticleFilter::smoothedTrack), as poses.csv's rows: the start (t of the first sample),
  // then one pose per step at its stamp, with its floor; x, y, yaw only (no covariance: the
  // ancestors' spread collapses far back, where every particle shares one ancestor, so it is no
  // uncertainty). Across a floor change the track goes on (map_switch keep) or, after a redraw,
  // the part before is smoothed on its own up to the switch (StepStamps::redrawn). Empty
  // otherwise.
  std::vector<StampedPose2d> smoothedPoses() const;

 private:
  void onStepEvent(const pdr_fusion::StepEvent& e);
  // pose_'s position, yaw and covariance from the filter's estimate.
  void takeEstimate();

  OfflineConfig config_;
  pdr_fusion::FusionPipeline attitude_;
  pdr_fusion::FusionPipeline step_stage_;
  std::unique_ptr<pdr_fuzzy::StepLengthEstimator> length_;
  std::unique_ptr<ParticleFilter> filter_;
  std::unique_ptr<FloorTracker> floor_tracker_;
  std::unique_ptr<ClimbDetector> climb_;  // with floor_tracker_
  DeadReckoning odom_;
  OfflinePose pose_;
  std::vector<OfflineStep> steps_;
  OfflineCounters counters_;
  StepStamps stamps_;  // the filter's steps' stamps (the start: the first sample's)
};

}  // namespace offline
}  // namespace pdr_localization
