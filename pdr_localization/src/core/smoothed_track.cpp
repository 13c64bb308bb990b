#include "pdr_localization/smoothed_track.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace pdr_localization {

void StepStamps::start(long steps, double t, int floor) {
  first_step_ = steps;
  t_.assign(1, t);
  floor_.assign(1, floor);
  frozen_.clear();
}

void StepStamps::add(double t, int floor) {
  if (t_.empty()) throw std::logic_error("StepStamps::add before start");
  t_.push_back(t);
  floor_.push_back(floor);
}

void StepStamps::redrawn(const std::vector<SmoothedPoint>& old_track, long steps) {
  if (t_.empty()) throw std::logic_error("StepStamps::redrawn before start");
  const long last = first_step_ + static_cast<long>(t_.size()) - 1;
  if (!old_track.empty() && old_track.back().step != last) {
    throw std::logic_error("StepStamps::redrawn: the old track ends at step " +
                           std::to_string(old_track.back().step) + ", the last stamp is step " +
                           std::to_string(last));
  }
  std::vector<StampedPose2d> dated = date(old_track);
  if (!old_track.empty()) dated.pop_back();  // the new initialisation stands for it
  frozen_ = std::move(dated);
  first_step_ = steps;
  t_.assign(1, t_.back());
  floor_.assign(1, floor_.back());
}

std::vector<StampedPose2d> StepStamps::date(const std::vector<SmoothedPoint>& track,
                                            std::size_t newest) const {
  const std::size_t total = frozen_.size() + track.size();
  const std::size_t skip = total > newest ? total - newest : 0;
  std::vector<StampedPose2d> out;
  out.reserve(total - skip);
  if (skip < frozen_.size())
    out.insert(out.end(), frozen_.begin() + static_cast<std::ptrdiff_t>(skip), frozen_.end());
  const std::size_t first = skip > frozen_.size() ? skip - frozen_.size() : 0;
  for (auto it = track.begin() + static_cast<std::ptrdiff_t>(first); it != track.end(); ++it) {
    const SmoothedPoint& p = *it;
    const long k = p.step - first_step_;
    if (k < 0 || k >= static_cast<long>(t_.size())) {
      throw std::logic_error("StepStamps: smoothed point of step " + std::to_string(p.step) +
                             " outside the steps recorded (" + std::to_string(first_step_) +
                             " to " +
                             std::to_string(first_step_ + static_cast<long>(t_.size()) - 1) + ")");
    }
    const auto i = static_cast<std::size_t>(k);
    out.push_back({t_[i], p.x, p.y, p.yaw, floor_[i]});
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
