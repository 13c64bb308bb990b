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
    // Lower envelope: the least-delayed pair of each of kSegments slices of the window, then a
    // least-squares line through those minima (their small positive bias is common to all).
    constexpr int kSegments = 8;
    double best[kSegments], at[kSegments];
    for (int k = 0; k < kSegments; ++k) best[k] = std::numeric_limits<double>::infinity();
    const double d0 = pairs_.front().device;
    for (const Pair& p : pairs_) {
      const int k = std::min(kSegments - 1, static_cast<int>((p.device - d0) / span * kSegments));
      const double r = p.host - p.device;
      if (r < best[k]) best[k] = r, at[k] = p.device;
    }
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int k = 0; k < kSegments; ++k) {
      if (!std::isfinite(best[k])) continue;
      const double x = at[k] - d0;
      n += 1, sx += x, sy += best[k], sxx += x * x, sxy += x * best[k];
    }
    const double den = n * sxx - sx * sx;
    if (n >= 3 && den > 0) {
      const double slope = (n * sxy - sx * sy) / den;
      skew = 1.0 + std::clamp(slope, -config_.max_drift, config_.max_drift);
    }
  }
  skew_ = skew;
  double best = std::numeric_limits<double>::infinity();
  for (const Pair& p : pairs_) best = std::min(best, p.host - skew_ * p.device);
  offset_ = best;
}

double DeviceTimeMapper::map(double device_t, double host_t) {
  if (started_) {
    const double predicted = offset_ + skew_ * device_t;
    if (device_t <= last_device_ || std::fabs(host_t - predicted) > config_.reset_threshold) {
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
