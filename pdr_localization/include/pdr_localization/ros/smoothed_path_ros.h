// particle_filter's smoothed track (~smooth): the filter's track smoothed over the walk so far
// (ParticleFilter::smoothedTrack, dated by StepStamps) on pdr/smoothed_path (nav_msgs/Path,
// latched), recomputed as SmoothingSchedule says (at most once per `period` of step time), when no
// step has come for `idle` wall seconds (the input stopped or ended), and on the service
// publish_smoothed_path (std_srvs/Trigger).
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <functional>
#include <string>
#include <vector>

#include "pdr_localization/particle_filter.h"
#include "pdr_localization/smoothed_track.h"

namespace pdr_localization {

struct SmoothedPathConfig {
  double period = 5.0;  // [s] of step time between recomputations at steps; 0 = every step
  double idle = 1.0;    // [s] wall time without a step before a stale track is published; 0 = never
  int max_length = 100000;  // poses kept (the newest), as pdr/path
  std::string frame = "map";
};

class SmoothedPathRos {
 public:
  // `filter` gives the node's filter of the moment (null before a map; replaced on a new map).
  SmoothedPathRos(ros::NodeHandle nh, const SmoothedPathConfig& config,
                  std::function<const ParticleFilter*()> filter);
  // The filter was (re)initialised at time t [s]: the track restarts (published at once: one
  // pose, replacing the old walk's).
  void restart(double t);
  // A new floor's map replaced the filter by a redrawn one (map_switch.h's kRedraw); before: the
  // old filter's smoothedTrack() just before the switch (StepStamps::redrawn: the walk so far
  // stays, smoothed up to the switch). With kKeepParticles nothing is to be called: the track
  // goes on.
  void redrawn(const std::vector<SmoothedPoint>& before);
  // The filter took a step stamped t [s].
  void step(double t);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) const;

 private:
  bool publish();  // false when there is no initialised filter
  bool serve(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  void idleCheck();

  SmoothedPathConfig config_;
  std::function<const ParticleFilter*()> filter_;
  ros::Publisher pub_;
  ros::ServiceServer srv_;
  ros::WallTimer idle_timer_;
  StepStamps stamps_;
  SmoothingSchedule schedule_;
  ros::WallTime last_step_wall_;
  long publications_ = 0;
  std::size_t last_poses_ = 0;
  double last_ms_ = 0.0, max_ms_ = 0.0;  // [ms] wall time of a recomputation (track + message)
};

}  // namespace pdr_localization
