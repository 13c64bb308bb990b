#include "pdr_localization/climb_detector.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pdr_localization/floor_tracker.h"

namespace pdr_localization {

std::string ClimbConfig::validate() const {
  std::ostringstream e;
  if (!(window > 0.0 && window <= 60.0)) {
    e << "window = " << window << " is outside (0, 60]";
  } else if (!(rate_threshold > 0.0 && rate_threshold < 10.0)) {
    e << "rate_threshold = " << rate_threshold << " is outside (0, 10)";
  } else if (!(length_sigma_ratio >= 0.0 && length_sigma_ratio <= 10.0)) {
    e << "length_sigma_ratio = " << length_sigma_ratio << " is outside [0, 10]";
  } else if (!(air_temperature > -50.0 && air_temperature < 60.0)) {
    e << "air_temperature = " << air_temperature << " is outside (-50, 60)";
  }
  return e.str();
}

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
