#include "pdr_driver/time_mapper.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdr_driver {
namespace {
constexpr double kMinStep = 1e-6;  // [s] strictly increasing output
constexpr unsigned kRefitEvery = 8;
}  // namespace

DeviceTimeMapper::DeviceTimeMapper(const TimeMapperConfig& config) : config_(config) {}

void DeviceTimeMapper::reset() {
  pairs_.clear();
  skew_ = 1.0;
  started_ = false;
  since_fit_ = 0;
  // last_out_ is kept: the output must not go backwards across a reset either.
}

void DeviceTimeMapper::refit() {
  since_fit_ = 0;
  const double span = pairs_.back().device - pairs_.front().device;
  double skew = 1.0;
  if (span >= config_.min_drift_span) {
    // Skew from the lower convex hull of (device time, host - device): the line below every pair
    // that is closest to them on average is the hull edge above the window's mean device time
    // (the one-way-delay skew estimator of Moon, Skelly and Towsley, 1999). Late pairs (jitter,
    // a delivered backlog) lie above the hull and do not tilt it.
    const double d0 = pairs_.front().device;
    hull_.clear();
    double mean = 0.0;
    for (const Pair& p : pairs_) {
      hull_.add(p.device - d0, p.host - p.device);
      mean += p.device - d0;
    }
    mean /= static_cast<double>(pairs_.size());
    double slope = 0.0;
    if (hull_.slopeAt(mean, slope))
      skew = 1.0 + std::clamp(slope, -config_.max_drift, config_.max_drift);
  }
  skew_ = skew;
  double best = std::numeric_limits<double>::infinity();
  for (const Pair& p : pairs_) best = std::min(best, p.host - skew_ * p.device);
  offset_ = best;
}

double DeviceTimeMapper::map(double device_t, double host_t) {
  if (started_) {
    const double predicted = offset_ + skew_ * device_t;
    const double late = host_t - predicted;
    if (device_t <= last_device_ || late < -config_.reset_threshold || late > config_.max_latency) {
      ++resets_;
      reset();
    }
  }
  if (!started_) {
    started_ = true;
    offset_ = host_t - device_t;
  }
  last_device_ = device_t;
  pairs_.push_back({device_t, host_t});
  while (pairs_.size() > 2 && pairs_.front().device < device_t - config_.window) pairs_.pop_front();
  // A pair below the current envelope changes the offset now; others at the next periodic refit.
  if (host_t - skew_ * device_t < offset_ || ++since_fit_ >= kRefitEvery) refit();
  double out = std::min(offset_ + skew_ * device_t, host_t);
  if (have_out_ && out <= last_out_) out = last_out_ + kMinStep;
  have_out_ = true;
  last_out_ = out;
  return out;
}

double BurstStamper::stamp(double host_t, std::size_t index, std::size_t count) {
  double t = host_t - static_cast<double>(count - 1 - std::min(index, count - 1)) * period_;
  if (have_last_ && t <= last_) t = last_ + kMinStep;
  have_last_ = true;
  last_ = t;
  return t;
}

}  // namespace pdr_driver
