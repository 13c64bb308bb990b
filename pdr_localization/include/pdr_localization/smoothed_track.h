// The particle filter's smoothed track (ParticleFilter::smoothedTrack) dated by the steps' stamps,
// and when a live node recomputes it. ROS-free. Units: time [s] as the steps' stamps, map frame
// [m], yaw [rad].
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "pdr_localization/particle_filter.h"

namespace pdr_localization {

// One point of a track with its time.
struct StampedPose2d {
  double t = 0.0;           // [s]
  double x = 0.0, y = 0.0;  // [m] map frame
  double yaw = 0.0;         // [rad] map frame
};

// The stamps of the filter's steps since its last (re)initialisation: smoothedTrack() numbers its
// points by FilterStats::steps (which a re-initialisation does not reset), this gives them times.
// 8 bytes per step.
class StepStamps {
 public:
  // The filter was (re)initialised at time t [s], having taken `steps` steps before
  // (FilterStats::steps then): its track's point number `steps` is dated t.
  void start(long steps, double t);
  // The filter took its next step, stamped t [s].
  void add(double t);
  bool started() const { return !t_.empty(); }
  // The newest `newest` points of `track` (all by default) with their times, oldest first; the
  // older ones are neither dated nor copied. Throws std::logic_error for a dated point whose
  // step was not recorded (before start() or after the last add()).
  std::vector<StampedPose2d> date(
      const std::vector<SmoothedPoint>& track,
      std::size_t newest = std::numeric_limits<std::size_t>::max()) const;

 private:
  long first_step_ = 0;
  std::vector<double> t_;  // t_[k]: stamp of step first_step_ + k
};

// When a live node recomputes the smoothed track. smoothedTrack() costs O(lineage nodes held +
// steps since the initialisation) per call (see lineageBytes(); with resampling the lines merge a
// few steps back, so it is about particles x the merge depth + steps), so it is not recomputed at
// every step: at a step when at least `period` of step time has passed since the last
// computation (or the step is stamped before it: time went back), and otherwise on request or
// when the input stops (the node's idle timer), then only when a step came since (stale()).
class SmoothingSchedule {
 public:
  // period [s] of step time, >= 0 and finite (0: at every step); throws std::invalid_argument.
  explicit SmoothingSchedule(double period);
  // The filter was (re)initialised: nothing computed yet.
  void restart();
  // A step stamped t [s] was filtered: true when the track is to be recomputed now.
  bool stepDue(double t);
  // A step came since the last computation.
  bool stale() const { return stale_; }
  // The track was computed with the steps up to time t [s].
  void computed(double t);
  double period() const { return period_; }

 private:
  double period_;
  bool have_computed_ = false;
  double last_computed_ = 0.0;
  bool stale_ = false;
};

}  // namespace pdr_localization
