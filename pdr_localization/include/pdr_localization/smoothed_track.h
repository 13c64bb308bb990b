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
  int floor = 0;            // the floor of the step's stamp (StepStamps), the map it was walked on
};

// The stamps (and floors) of the filter's steps since its last (re)initialisation: smoothedTrack()
// numbers its points by FilterStats::steps (which a re-initialisation does not reset), this gives
// them times. 12 bytes per step.
//
// Across a floor change (map_switch.h): with kKeepParticles the particles and their lineage go
// on, so do the stamps (nothing to call). With kRedraw the new cloud is drawn around the old
// estimate, not from particles: no new particle has an ancestor in the old cloud, so the later
// walls cannot weigh the old particles. redrawn() then freezes the old filter's track as smoothed
// until the switch (its last weights), and the new filter's track follows it; the new
// initialisation stands for the pose of the last step before the switch (no step between), so
// it takes that step's stamp and floor, and the old track's last point is dropped: one point per
// step either way.
class StepStamps {
 public:
  // The filter was (re)initialised at time t [s], having taken `steps` steps before
  // (FilterStats::steps then), on `floor`: its track's point number `steps` is dated t. Forgets
  // any frozen track (a new belief).
  void start(long steps, double t, int floor = 0);
  // The filter took its next step, stamped t [s], on `floor`.
  void add(double t, int floor = 0);
  // The filter was replaced by a redrawn one (map_switch.h's kRedraw) whose initialisation is
  // numbered `steps`; old_track: the old filter's smoothedTrack() just before. Its points but the
  // last are dated and kept; the new point `steps` takes the last stamp. Throws std::logic_error
  // before start() or when old_track does not end at the last stamp.
  void redrawn(const std::vector<SmoothedPoint>& old_track, long steps);
  bool started() const { return !t_.empty(); }
  // The newest `newest` points (all by default) of the frozen track and then `track`, with their
  // times, oldest first; the older ones are neither dated nor copied. Throws std::logic_error for
  // a dated point whose step was not recorded (before start() or after the last add()).
  std::vector<StampedPose2d> date(
      const std::vector<SmoothedPoint>& track,
      std::size_t newest = std::numeric_limits<std::size_t>::max()) const;
  std::size_t frozenPoints() const { return frozen_.size(); }

 private:
  long first_step_ = 0;
  std::vector<double> t_;              // t_[k]: stamp of step first_step_ + k
  std::vector<int> floor_;             // floor_[k]: its floor
  std::vector<StampedPose2d> frozen_;  // the tracks of the filters before redraws, dated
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
