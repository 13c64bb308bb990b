// The steps rviz_markers draws, ROS-free. A step waits for the filter's first pose stamped at or
// after it (the filter publishes its pose after the step that moved it) and is then marked at
// that pose. The newest `capacity` marks are kept, so every publication can show the whole
// (bounded) walk: pdr/step_markers is latched, and a subscriber that comes late (rviz started
// after the walk) receives the last publication only (StepMarkers builds them). A step stamped
// before the previous one (a bag that loops) clears the marks and the waiting steps: the new pass
// starts afresh.
#pragma once

#include <cstddef>
#include <deque>
#include <string>

namespace pdr_launch {

struct TrailPose {
  double stamp = 0.0;                // [s]
  std::string frame;                 // the pose's frame (map)
  double x = 0.0, y = 0.0, z = 0.0;  // [m] in frame
};

struct StepMark {
  long id = 0;          // counts from 0 since the last restart (rviz's marker id)
  double length = 0.0;  // [m] the step's estimated length
  TrailPose pose;       // where and when it was marked
};

class StepTrail {
 public:
  // A publication carries a dot (24 bytes) per kept step and a few labels; 2000 steps is more
  // than a floor's walk.
  static constexpr std::size_t kMaxCapacity = 2000;
  // Steps kept waiting for a pose when none comes (no filter running).
  static constexpr std::size_t kMaxPending = 100;

  // capacity in [1, kMaxCapacity]; throws std::invalid_argument otherwise.
  explicit StepTrail(std::size_t capacity);

  // A step of `length` [m] stamped `stamp` [s]. Returns true when it was stamped before the
  // previous step: everything was cleared first (and this step waits as the new pass's first).
  bool addStep(double stamp, double length);

  // Marks the waiting steps stamped at or before pose.stamp at that pose, dropping the oldest
  // marks beyond the capacity. Returns how many steps it marked.
  std::size_t addPose(const TrailPose& pose);

  const std::deque<StepMark>& marks() const { return marks_; }
  std::size_t capacity() const { return capacity_; }

 private:
  struct PendingStep {
    double stamp, length;
  };

  std::size_t capacity_;
  bool have_step_ = false;
  double last_step_ = 0.0;  // [s] stamp of the newest step
  long next_id_ = 0;
  std::deque<PendingStep> pending_;
  std::deque<StepMark> marks_;
};

}  // namespace pdr_launch
