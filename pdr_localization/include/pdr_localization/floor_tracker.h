// Which floor the walker is on, from a barometer. ROS-free. Units: pressure [Pa], heights [m],
// time [s] as the samples' stamps, temperature [degC].
//
// Static pressure -> altitude by the hypsometric equation of an isothermal air column,
// z = H ln(p_ref / p) with the scale height H = R_d T / g; the median of the last
// kMedianSamples pressures (a wild sample or two, still in range, never reach the altitude: one
// 6 kPa off would lift a 2 s low-pass at 25 Hz by 10 m); smoothed by a first-order low-pass
// (time constant smoothing_time); referenced to the start floor (the mean over the first
// reference_time seconds is that floor's level floor_bounds[start_floor]). A floor change is
// declared when the smoothed altitude has stayed beyond change_fraction of the storey (above
// b[k] + f (b[k+1] - b[k]) going up, below b[k] - f (b[k] - b[k-1]) going down) for hold_time;
// the new floor is the one whose level is nearest (a lift may pass several), clamped to the
// floors that exist. With rest_time > 0, an altitude that has stayed within rest_band for
// rest_time near the current floor's level re-references it to that level (slow weather drift).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "pdr_localization/field_ranges.h"

namespace pdr_localization {

struct FloorTrackerConfig {
  // Heights [m] of the floors' levels and the top: floor k spans [b[k], b[k+1]) (map_loader's
  // ~floor_bounds); only differences are used (the storey heights).
  std::vector<double> floor_bounds{0.0, 2.0};
  int start_floor = 0;            // [0, floors - 1]
  double air_temperature = 20.0;  // [degC] (-50, 60): the column's temperature (indoor air)
  double smoothing_time = 2.0;    // [s] (0, 60]: low-pass time constant
  double reference_time = 5.0;    // [s] [0, 120]: the start floor's level is the mean over this
  double change_fraction = 0.75;  // (0.5, 1): of the storey height, beyond which a change counts
  double hold_time = 2.0;         // [s] [0, 60]: how long it must stay beyond
  double rest_time = 30.0;        // [s] [0, 3600]: 0 = never re-reference
  double rest_band = 0.3;         // [m] (0, 10]: altitude spread that still counts as at rest
  std::string validate() const;   // empty when valid, else field, value and range
};

// The numeric fields' ranges, one table for FloorTrackerConfig::validate and the node (each
// field's parameter has its name).
using FloorTrackerRange = FieldRange<FloorTrackerConfig>;
const std::vector<FloorTrackerRange>& floorTrackerRanges();

// Scale height [m] of dry air at the temperature [degC]: dz = H dp / p.
double scaleHeight(double air_temperature);

// A pressure [Pa] a barometer can read in a building (finite, 300..1100 hPa).
bool isBarometerPressure(double pressure);

// What one sample did.
enum class PressureUpdate {
  kAccepted,       // filtered
  kRejected,       // not a pressure a barometer can read here (NaN, <= 0, outside 300..1100 hPa)
  kTimeNotRising,  // stamped at or before the previous sample: not filtered; holds restarted
};

struct FloorTrackerCounters {
  uint64_t samples = 0;       // accepted
  uint64_t rejected = 0;      // bad pressure values
  uint64_t time_resets = 0;   // samples stamped at or before the one before
  uint64_t changes = 0;       // floor changes declared
  uint64_t clamped = 0;       // times the altitude said a floor that does not exist
  uint64_t rereferences = 0;  // rest re-references
  uint64_t spikes = 0;        // accepted samples more than kSpikeHeight from the window's median
};

class FloorTracker {
 public:
  // The median window (at 25 Hz 0.16 s: it delays a climb by 2 samples) and what counts as a
  // spike: 1 m, 4 sigma of the noisiest BMP280 setting, 6 times what a lift climbs in 0.16 s.
  static constexpr int kMedianSamples = 5;
  static constexpr double kSpikeHeight = 1.0;  // [m]

  // Throws std::invalid_argument naming the field (validate()).
  explicit FloorTracker(const FloorTrackerConfig& config);

  // One sample: static pressure [Pa] at time t [s].
  PressureUpdate update(double t, double pressure);

  int floor() const { return floor_; }
  int floors() const { return static_cast<int>(config_.floor_bounds.size()) - 1; }
  // True once the reference period is over (floor changes are declared only then).
  bool referenced() const { return referenced_; }
  // Smoothed altitude [m] in floor_bounds' heights (the start floor's level at the start).
  double altitude() const { return altitude_; }
  // Altitude [m] the last accepted sample alone says (not smoothed).
  double rawAltitude() const { return raw_altitude_; }
  // The time [s] of the last declared change (0 before any).
  double lastChangeTime() const { return last_change_t_; }
  const FloorTrackerCounters& counters() const { return counters_; }
  const FloorTrackerConfig& config() const { return config_; }

 private:
  double level(int k) const { return config_.floor_bounds[static_cast<std::size_t>(k)]; }
  double storeyAbove(int k) const;   // [m] b[k+1] - b[k] (the top floor: its own height)
  double storeyBelow(int k) const;   // [m] b[k] - b[k-1] (the ground floor: its own height)
  int nearestFloor(double z) const;  // may lie outside [0, floors - 1]
  void decide(double t);
  void rest(double t);
  double median(double pressure);  // of the window with `pressure` added

  FloorTrackerConfig config_;
  double scale_height_;
  FloorTrackerCounters counters_;
  bool have_sample_ = false;
  double last_t_ = 0.0;
  double first_t_ = 0.0;
  std::array<double, kMedianSamples> window_{};  // [Pa] the last pressures, a ring
  int window_size_ = 0, window_next_ = 0;
  double p0_ = 0.0;        // [Pa] first sample: u = H ln(p0 / p)
  double u_smooth_ = 0.0;  // [m] smoothed u
  double offset_ = 0.0;    // [m] altitude = u_smooth - offset
  double ref_sum_ = 0.0;   // [m] sum of u over the reference period
  long ref_count_ = 0;
  bool referenced_ = false;
  double altitude_ = 0.0, raw_altitude_ = 0.0;
  int floor_ = 0;
  bool pending_ = false;
  double pending_since_ = 0.0;
  bool clamped_episode_ = false;
  double rest_anchor_ = 0.0, rest_since_ = 0.0;
  double last_change_t_ = 0.0;
};

}  // namespace pdr_localization
