#include "pdr_launch/step_trail.h"

#include <stdexcept>
#include <string>

namespace pdr_launch {

StepTrail::StepTrail(std::size_t capacity) : capacity_(capacity) {
  if (capacity < 1 || capacity > kMaxCapacity) {
    throw std::invalid_argument("max_markers = " + std::to_string(capacity) + " is outside [1, " +
                                std::to_string(kMaxCapacity) + "]");
  }
}

bool StepTrail::addStep(double stamp, double length) {
  const bool went_back = have_step_ && stamp < last_step_;
  if (went_back) {
    pending_.clear();
    marks_.clear();
    next_id_ = 0;
  }
  have_step_ = true;
  last_step_ = stamp;
  pending_.push_back({stamp, length});
  if (pending_.size() > kMaxPending) pending_.pop_front();
  return went_back;
}

std::size_t StepTrail::addPose(const TrailPose& pose) {
  std::size_t marked = 0;
  while (!pending_.empty() && pending_.front().stamp <= pose.stamp) {
    marks_.push_back({next_id_++, pending_.front().length, pose});
    pending_.pop_front();
    ++marked;
  }
  while (marks_.size() > capacity_) marks_.pop_front();
  return marked;
}

}  // namespace pdr_launch
