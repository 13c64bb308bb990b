#include "pdr_localization/climb_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pdr_localization/floor_tracker.h"

namespace pdr_localization {

const std::vector<FieldRange<ClimbConfig>>& climbRanges() {
  using C = ClimbConfig;
  static const std::vector<FieldRange<C>> ranges = {
      {"window", "climb_window", &C::window, 0, 60, true, false},                         // s
      {"rate_threshold", "climb_rate_threshold", &C::rate_threshold, 0, 10, true, true},  // m/s
      {"length_sigma_ratio", "climb_length_sigma", &C::length_sigma_ratio, 0, 10, false, false},
      {"air_temperature", "air_temperature", &C::air_temperature, -50, 60, true, true},  // degC
  };
  return ranges;
}

std::string ClimbConfig::validate() const { return firstFieldOutOfRange(*this, climbRanges()); }

ClimbDetector::ClimbDetector(const ClimbConfig& config)
    : config_(config), scale_height_(scaleHeight(config.air_temperature)) {
  const std::string error = config.validate();
  if (!error.empty()) throw std::invalid_argument("ClimbConfig: " + error);
}

void ClimbDetector::addPressure(double t, double pressure) {
  if (!std::isfinite(t) || !isBarometerPressure(pressure)) {
    ++counters_.rejected;
    return;
  }
  if (!samples_.empty() && t <= samples_.back().first) {
    ++counters_.time_resets;
    samples_.clear();
  }
  if (samples_.empty()) p0_ = pressure;
  ++counters_.pressures;
  samples_.emplace_back(t, scale_height_ * std::log(p0_ / pressure));
  while (samples_.front().first < t - config_.window - kHistory) samples_.pop_front();
}

double ClimbDetector::rateAt(double t, double* standard_error) const {
  // Least squares z = a + b (s - t) over the samples stamped in (t - window, t].
  double n = 0.0, sx = 0.0, sz = 0.0, sxx = 0.0, sxz = 0.0, szz = 0.0, first = t;
  for (auto it = samples_.rbegin(); it != samples_.rend() && it->first > t - config_.window; ++it) {
    if (it->first > t) continue;
    const double x = it->first - t, z = it->second;
    n += 1.0;
    sx += x;
    sz += z;
    sxx += x * x;
    sxz += x * z;
    szz += z * z;
    first = it->first;
  }
  if (standard_error) *standard_error = NAN;
  if (n < kMinSamples || t - first < 0.5 * config_.window) return NAN;
  const double cxx = sxx - sx * sx / n, cxz = sxz - sx * sz / n, czz = szz - sz * sz / n;
  if (!(cxx > 0.0)) return NAN;
  const double slope = cxz / cxx;
  if (standard_error) {
    const double residual = std::max(0.0, czz - slope * cxz);  // rounding can make it negative
    *standard_error = std::sqrt(residual / (n - 2.0) / cxx);
  }
  return slope;
}

StepInput ClimbDetector::apply(const StepInput& step) {
  if (config_.length_sigma_ratio == 0.0) return step;
  double standard_error = NAN;
  const double rate = rateAt(step.t, &standard_error);
  if (std::isnan(rate)) {
    ++counters_.steps_no_rate;
    return step;
  }
  const double size = std::fabs(rate);
  if (size <= config_.rate_threshold || size <= kSignificance * standard_error) return step;
  ++counters_.climbing_steps;
  StepInput out = step;
  const double sigma = config_.length_sigma_ratio * step.length;
  out.length_variance += sigma * sigma;
  out.scaled = false;
  return out;
}

}  // namespace pdr_localization
