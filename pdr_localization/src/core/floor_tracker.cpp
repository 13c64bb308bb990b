#include "pdr_localization/floor_tracker.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pdr_localization {
namespace {

constexpr double kDryAirGasConstant = 287.05;  // [J/(kg K)] R_d
constexpr double kStandardGravity = 9.80665;   // [m/s^2]
constexpr double kZeroCelsius = 273.15;        // [K]
// What a barometer can read in a building: 300..1100 hPa (the range of the BMP280, LPS22HB and
// MS5611 class; -500 m .. 9000 m in the standard atmosphere). Anything else is a bad sample.
constexpr double kMinPressure = 30000.0;   // [Pa]
constexpr double kMaxPressure = 110000.0;  // [Pa]

}  // namespace

const std::vector<FloorTrackerRange>& floorTrackerRanges() {
  using C = FloorTrackerConfig;
  static const std::vector<FloorTrackerRange> ranges = {
      {"air_temperature", "air_temperature", &C::air_temperature, -50, 60, true, true},  // degC
      {"smoothing_time", "smoothing_time", &C::smoothing_time, 0, 60, true, false},      // s
      {"reference_time", "reference_time", &C::reference_time, 0, 120, false, false},    // s
      {"change_fraction", "change_fraction", &C::change_fraction, 0.5, 1, true, true},
      {"hold_time", "hold_time", &C::hold_time, 0, 60, false, false},    // s
      {"rest_time", "rest_time", &C::rest_time, 0, 3600, false, false},  // s
      {"rest_band", "rest_band", &C::rest_band, 0, 10, true, false},     // m
  };
  return ranges;
}

std::string FloorTrackerConfig::validate() const {
  std::string out_of_range = firstFieldOutOfRange(*this, floorTrackerRanges());
  if (!out_of_range.empty()) return out_of_range;
  std::ostringstream e;
  if (floor_bounds.size() < 2) {
    e << "floor_bounds has " << floor_bounds.size() << " heights: at least 2 (one floor)";
    return e.str();
  }
  for (std::size_t k = 0; k < floor_bounds.size(); ++k) {
    if (!std::isfinite(floor_bounds[k]) || (k > 0 && !(floor_bounds[k] > floor_bounds[k - 1]))) {
      e << "floor_bounds[" << k << "] = " << floor_bounds[k]
        << " must be finite and exceed the previous height";
      return e.str();
    }
  }
  const int top = static_cast<int>(floor_bounds.size()) - 2;
  if (start_floor < 0 || start_floor > top) {
    e << "start_floor = " << start_floor << " is outside [0, " << top << "]";
  }
  return e.str();
}

bool isBarometerPressure(double pressure) {
  return std::isfinite(pressure) && pressure >= kMinPressure && pressure <= kMaxPressure;
}

double scaleHeight(double air_temperature) {
  return kDryAirGasConstant * (air_temperature + kZeroCelsius) / kStandardGravity;
}

FloorTracker::FloorTracker(const FloorTrackerConfig& config)
    : config_(config), scale_height_(scaleHeight(config.air_temperature)) {
  const std::string error = config.validate();
  if (!error.empty()) throw std::invalid_argument("FloorTrackerConfig: " + error);
  floor_ = config.start_floor;
  altitude_ = raw_altitude_ = level(floor_);
}

double FloorTracker::storeyAbove(int k) const {
  const int top = floors() - 1;
  return k < top ? level(k + 1) - level(k) : level(top + 1) - level(top);
}

double FloorTracker::storeyBelow(int k) const {
  return k > 0 ? level(k) - level(k - 1) : level(1) - level(0);
}

int FloorTracker::nearestFloor(double z) const {
  const int top = floors() - 1;
  // Beyond the floors that exist, storeys of the outermost floor's height.
  if (z >= level(top))
    return top + static_cast<int>(std::lround((z - level(top)) / storeyAbove(top)));
  if (z <= level(0)) return -static_cast<int>(std::lround((level(0) - z) / storeyBelow(0)));
  int best = 0;
  for (int k = 1; k <= top; ++k)
    if (std::fabs(z - level(k)) < std::fabs(z - level(best))) best = k;
  return best;
}

PressureUpdate FloorTracker::update(double t, double pressure) {
  if (!std::isfinite(t) || !isBarometerPressure(pressure)) {
    ++counters_.rejected;
    return PressureUpdate::kRejected;
  }
  if (have_sample_ && t <= last_t_) {
    // A bag loop or a clock reset: the filter keeps its altitude (no jump), the holds restart on
    // the new time line.
    ++counters_.time_resets;
    last_t_ = t;
    pending_ = false;
    rest_anchor_ = altitude_;
    rest_since_ = t;
    if (!referenced_) first_t_ = t;
    return PressureUpdate::kTimeNotRising;
  }
  const double p = median(pressure);
  if (std::fabs(scale_height_ * std::log(p / pressure)) > kSpikeHeight) ++counters_.spikes;
  double u = 0.0;
  if (!have_sample_) {
    have_sample_ = true;
    p0_ = p;
    first_t_ = t;
    u_smooth_ = 0.0;
  } else {
    u = scale_height_ * std::log(p0_ / p);
    const double a = 1.0 - std::exp(-(t - last_t_) / config_.smoothing_time);
    u_smooth_ += a * (u - u_smooth_);
  }
  last_t_ = t;
  ++counters_.samples;
  if (!referenced_) {
    ref_sum_ += u;
    ++ref_count_;
    offset_ = ref_sum_ / static_cast<double>(ref_count_) - level(config_.start_floor);
    if (t - first_t_ >= config_.reference_time) {
      referenced_ = true;
      rest_anchor_ = u_smooth_ - offset_;
      rest_since_ = t;
    }
  }
  altitude_ = u_smooth_ - offset_;
  raw_altitude_ = scale_height_ * std::log(p0_ / pressure) - offset_;
  if (referenced_) {
    decide(t);
    rest(t);
  }
  return PressureUpdate::kAccepted;
}

double FloorTracker::median(double pressure) {
  window_[static_cast<std::size_t>(window_next_)] = pressure;
  window_next_ = (window_next_ + 1) % kMedianSamples;
  window_size_ = std::min(window_size_ + 1, kMedianSamples);
  std::array<double, kMedianSamples> sorted = window_;
  const auto end = sorted.begin() + window_size_;
  const auto mid = sorted.begin() + window_size_ / 2;
  std::nth_element(sorted.begin(), mid, end);
  if (window_size_ % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(sorted.begin(), mid));  // the two middle ones
}

void FloorTracker::decide(double t) {
  const int k = floor_;
  const double up = level(k) + config_.change_fraction * storeyAbove(k);
  const double down = level(k) - config_.change_fraction * storeyBelow(k);
  const bool rising = altitude_ > up;
  if (!rising && !(altitude_ < down)) {
    pending_ = false;
    clamped_episode_ = false;
    return;
  }
  if (!pending_) {
    pending_ = true;
    pending_since_ = t;
  }
  if (t - pending_since_ < config_.hold_time) return;
  int target = nearestFloor(altitude_);
  target = rising ? std::max(target, k + 1) : std::min(target, k - 1);
  const int clamped = std::clamp(target, 0, floors() - 1);
  if (clamped != target && !clamped_episode_) {
    ++counters_.clamped;
    clamped_episode_ = true;  // once per excursion, not once per sample
  }
  if (clamped == k) return;
  floor_ = clamped;
  ++counters_.changes;
  last_change_t_ = t;
  pending_ = false;
  rest_anchor_ = altitude_;
  rest_since_ = t;
}

void FloorTracker::rest(double t) {
  if (config_.rest_time <= 0.0) return;
  if (std::fabs(altitude_ - rest_anchor_) > config_.rest_band) {
    rest_anchor_ = altitude_;
    rest_since_ = t;
    return;
  }
  if (t - rest_since_ < config_.rest_time || pending_) return;
  // Only near the floor's level: a walker resting on a stair or a half-landing is not there.
  const double near =
      (1.0 - config_.change_fraction) * std::min(storeyAbove(floor_), storeyBelow(floor_));
  const double off = altitude_ - level(floor_);
  rest_since_ = t;
  if (std::fabs(off) >= near) return;
  offset_ += off;
  altitude_ -= off;
  raw_altitude_ -= off;
  rest_anchor_ = altitude_;
  ++counters_.rereferences;
}

}  // namespace pdr_localization
