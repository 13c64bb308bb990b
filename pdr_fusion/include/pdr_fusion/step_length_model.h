// A simple step-length model for dead reckoning until the fuzzy estimator (pdr_fuzzy) lands:
//   L = ratio * height * sqrt(frequency / reference_frequency), clamped to
//       [min_ratio * height, max_ratio * height],
// i.e. the usual step length of about 0.415 x body height at a cadence of 1.8 steps/s, longer
// for quicker steps (step length grows with cadence, roughly as its square root over the
// normal walking range). Standard deviation: relative_sigma * L. ROS-free; SI units.
#pragma once

#include <string>

namespace pdr_fusion {

struct StepLengthConfig {
  double walker_height = 1.70;       // [m] [0.5, 2.5]
  double ratio = 0.415;              // [-] (0, 1]
  double reference_frequency = 1.8;  // [Hz] (0, 5]
  double min_ratio = 0.15;           // [-] (0, ratio]
  double max_ratio = 0.65;           // [-] [ratio, 1.5]
  double relative_sigma = 0.1;       // [-] [0, 1]
};

void validate(const StepLengthConfig& c, const std::string& prefix = "step_length.");

class StepLengthModel {
 public:
  explicit StepLengthModel(const StepLengthConfig& config);  // throws ConfigError
  double length(double frequency) const;                     // [m]
  double variance(double frequency) const;                   // [m^2]

 private:
  StepLengthConfig config_;
};

}  // namespace pdr_fusion
