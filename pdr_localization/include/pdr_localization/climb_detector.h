// Steps on stairs, from a barometer. ROS-free. Units: pressure [Pa], heights [m], time [s] as the
// samples' stamps.
//
// The step-length models (the fuzzy base, Weinberg, Kim, ...) are models of walking on the level.
// On stairs the horizontal step is the tread (about 0.25-0.35 m), whatever the stride the model
// reads from the body's bounce: on the simulator's two_floors walk the fuzzy base makes the 0.28 m
// treads about 0.42 m (pdr_localization's README, "Floor changes"). How far off is set by the
// building's stairs (rise over run from about 0.5 to 0.8 in building codes) and is not known here,
// so nothing corrects the length; instead a step taken while the altitude climbs or falls faster
// than `rate_threshold` gets its length's uncertainty widened by `length_sigma_ratio` times the
// length (added in quadrature) and is taken without the particles' step-length scale
// (StepInput::scaled false), so that the particle filter lets the stairwell's walls, not the
// level-walking model, decide how far the walker went, and does not select step-length scales on
// such steps.
//
// The vertical rate at a step is the slope of the least-squares line through the pressure
// altitude z = H ln(p0 / p) (H the scale height, p0 the first sample) of the samples stamped in
// (t - window, t], the step's end t, counted when it also exceeds kSignificance of its standard
// error: the samples after the step are not used, so the rate does not
// depend on when the step reaches the detector (pdr_offline and the particle_filter node, which
// get the step at different moments, see the same samples).
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "pdr_localization/field_ranges.h"
#include "pdr_localization/motion_model.h"

namespace pdr_localization {

struct ClimbConfig {
  // [s] (0, 60]: the slope's window. At 2 s the simulator's BMP280 at 25 Hz (whole pascals, 8 cm
  // steps) gives 0.02 m/s RMS, 0.05 m/s at most, on the level; stairs climb at 0.2-0.35 m/s.
  double window = 2.0;
  // [m/s] (0, 10): |rate| above it is a climb. A 1:12 ramp (the steepest wheelchair ramp) walked at
  // 1.2 m/s rises 0.1 m/s; stairs climb two to three times as fast.
  double rate_threshold = 0.1;
  // [-] [0, 10]: the length's sigma added on a climbing step, in parts of its length (1: the
  // length is known to its order of magnitude only). 0 turns the widening off.
  double length_sigma_ratio = 1.0;
  double air_temperature = 20.0;  // [degC] (-50, 60): for the scale height
  std::string validate() const;   // empty when valid, else field, value and range
};

// The fields' ranges, one table for ClimbConfig::validate and the particle_filter node (its
// parameters ~climb_window, ~climb_rate_threshold, ~climb_length_sigma, ~air_temperature).
const std::vector<FieldRange<ClimbConfig>>& climbRanges();

struct ClimbCounters {
  std::uint64_t pressures = 0;       // accepted samples
  std::uint64_t rejected = 0;        // not a pressure (NaN, <= 0, outside 300..1100 hPa)
  std::uint64_t time_resets = 0;     // a sample stamped at or before the previous one: restart
  std::uint64_t climbing_steps = 0;  // steps widened
  std::uint64_t steps_no_rate = 0;   // steps with too few samples in their window to tell
};

class ClimbDetector {
 public:
  // Samples kept behind the newest, beyond the window: a step reaches the detector after its end
  // (the step detector holds it until it is confirmed, up to a few periods).
  static constexpr double kHistory = 10.0;  // [s]
  // A window with fewer samples, or covering less than half its length, tells no rate.
  static constexpr int kMinSamples = 5;
  // A climb must also stand out of the barometer's noise: its rate at least this many of the
  // slope's standard errors (from the line's residuals) from zero. With a BMP280's noisiest
  // setting (3.1 Pa a sample) the 2 s slope on the level reads up to 0.26 m/s, past the
  // threshold at 13 % of the steps; its standard error, ~0.065 m/s, keeps them out.
  static constexpr double kSignificance = 3.0;

  explicit ClimbDetector(const ClimbConfig& config);  // std::invalid_argument naming the field

  // One barometer sample. A bad pressure is counted and ignored; a stamp at or before the previous
  // sample's (a bag looping) restarts the detector with this sample.
  void addPressure(double t, double pressure);

  // [m/s] vertical rate at time t (up positive) from the samples in (t - window, t]; NaN when they
  // cannot tell (too few, or t older than the samples kept). `standard_error`: the slope's [m/s].
  double rateAt(double t, double* standard_error = nullptr) const;

  // The step as the particle filter should take it: the same, or with its length variance widened
  // and `scaled` false when rateAt(step.t) is a climb (beyond rate_threshold and kSignificance
  // standard errors); counts.
  StepInput apply(const StepInput& step);

  const ClimbCounters& counters() const { return counters_; }
  const ClimbConfig& config() const { return config_; }

 private:
  ClimbConfig config_;
  double scale_height_;
  double p0_ = 0.0;                                // [Pa] first sample
  std::deque<std::pair<double, double>> samples_;  // (t, altitude), oldest first
  ClimbCounters counters_;
};

}  // namespace pdr_localization
