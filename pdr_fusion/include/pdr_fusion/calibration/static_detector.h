// Finds the still parts of a continuous multi-position recording, as IMU-TK does (Tedaldi et al.,
// ICRA 2014): the noise level is measured on the still start of the recording, and a sample is
// still when the variance of the readings in a window centred on it stays below a multiple of that
// noise. Thresholds therefore adapt to the sensor (counts, g or m/s^2 alike). ROS-free.
#pragma once

#include <functional>

#include "pdr_fusion/calibration/calibration_types.h"

namespace pdr_fusion {
namespace calibration {

struct StaticDetectorConfig {
  double initial_still_duration = 50.0;  // [s] the recording starts still for this long
  double window_duration = 1.0;          // [s] variance window (IMU-TK: 101 samples at 100 Hz)
  double threshold_multiplier = 6.0;     // still when window variance < multiplier * initial
  double min_interval_duration = 1.0;    // [s] shorter still parts are not intervals
};

struct StaticDetection {
  std::vector<StaticInterval> intervals;  // in time order, the still start included
  double initial_variance = 0.0;          // |per-axis variance| over the still start [raw units^2]
  double threshold = 0.0;                 // variance threshold used [raw units^2]
  double sample_period = 0.0;             // median time step [s]
};

// Errors: kBadConfig, kNonFinite (naming the sample and axis), kTooFewSamples (recording shorter
// than the still start plus a window), kNoStillStart (start not still at the threshold).
Outcome<StaticDetection> detectStaticIntervals(const TriadSeries& series,
                                               const StaticDetectorConfig& config);

// The window variance norm of every sample (for plots and diagnostics) [raw units^2].
std::vector<double> windowVarianceNorm(const TriadSeries& series, std::size_t half_window);

}  // namespace calibration
}  // namespace pdr_fusion
