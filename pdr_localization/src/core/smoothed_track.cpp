#include "pdr_localization/smoothed_track.h"

#include <cmath>
#include <stdexcept>

namespace pdr_localization {

void StepStamps::start(long steps, double t) {
  first_step_ = steps;
  t_.assign(1, t);
}

void StepStamps::add(double t) {
  if (t_.empty()) throw std::logic_error("StepStamps::add before start");
  t_.push_back(t);
}

std::vector<StampedPose2d> StepStamps::date(const std::vector<SmoothedPoint>& track,
                                            std::size_t newest) const {
  const std::size_t first = track.size() > newest ? track.size() - newest : 0;
  std::vector<StampedPose2d> out;
  out.reserve(track.size() - first);
  for (auto it = track.begin() + static_cast<std::ptrdiff_t>(first); it != track.end(); ++it) {
    const SmoothedPoint& p = *it;
    const long k = p.step - first_step_;
    if (k < 0 || k >= static_cast<long>(t_.size())) {
      throw std::logic_error("StepStamps: smoothed point of step " + std::to_string(p.step) +
                             " outside the steps recorded (" + std::to_string(first_step_) +
                             " to " +
                             std::to_string(first_step_ + static_cast<long>(t_.size()) - 1) + ")");
    }
    out.push_back({t_[static_cast<std::size_t>(k)], p.x, p.y, p.yaw});
  }
  return out;
}

SmoothingSchedule::SmoothingSchedule(double period) : period_(period) {
  if (!(period >= 0.0 && std::isfinite(period))) {
    throw std::invalid_argument("smoothing period = " + std::to_string(period) +
                                " is outside [0, inf)");
  }
}

void SmoothingSchedule::restart() {
  have_computed_ = false;
  stale_ = false;
}

bool SmoothingSchedule::stepDue(double t) {
  stale_ = true;
  // A step stamped before the last computation (time went back) is due as well.
  return !have_computed_ || t < last_computed_ || t - last_computed_ >= period_;
}

void SmoothingSchedule::computed(double t) {
  have_computed_ = true;
  last_computed_ = t;
  stale_ = false;
}

}  // namespace pdr_localization
