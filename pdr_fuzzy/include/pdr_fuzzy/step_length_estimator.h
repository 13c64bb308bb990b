// Step-length estimators behind one interface: the Mamdani fuzzy base of the paper and the
// baselines users compare against (Weinberg, Kim, constant, height-scaled). Plain values in,
// SI units; callable from the node and from an offline runner alike.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pdr_fuzzy/mamdani_engine.h"
#include "pdr_fuzzy/rule_base.h"

namespace pdr_fuzzy {

// The features of one detected step (pdr_msgs/StepEvent carries the same fields).
struct StepFeatures {
  double frequency = 0.0;           // [Hz] 1 / period
  double strength = 0.0;            // [m/s] integral over the step of | |specific force| - g |
  double vertical_p2p = 0.0;        // [m/s^2] peak-to-peak vertical acceleration (Weinberg)
  double period = 0.0;              // [s] step duration; 0 = use 1 / frequency
  double frequency_variance = 0.0;  // [Hz^2]
  double strength_variance = 0.0;   // [m^2/s^2]
};

struct StepLengthEstimate {
  double length = 0.0;    // [m]
  double variance = 0.0;  // [m^2]: model variance plus the input variances propagated
  bool valid = false;     // false for invalid features (non-finite, frequency <= 0, ...) or when
                          // no rule fired; length is then NaN
  bool out_of_range = false;  // an input was outside the model's range and was clamped
};

struct EstimatorCounters {
  std::uint64_t steps = 0;
  std::uint64_t invalid_inputs = 0;  // rejected features
  std::uint64_t out_of_range = 0;    // steps with an input clamped to the model's range
  std::uint64_t no_rule_fired = 0;   // fuzzy: steps where no rule fired
};

class StepLengthEstimator {
 public:
  virtual ~StepLengthEstimator() = default;
  StepLengthEstimate estimate(const StepFeatures& step);
  virtual std::string name() const = 0;
  const EstimatorCounters& counters() const { return counters_; }

 protected:
  // Called with features that passed the common checks (finite, frequency > 0, strength >= 0,
  // vertical_p2p >= 0, variances >= 0).
  virtual StepLengthEstimate compute(const StepFeatures& step) = 0;
  EstimatorCounters counters_;
};

// Mamdani base (makeStepLengthEstimator rescales it to a walker height by scaleForHeight).
class FuzzyStepLength : public StepLengthEstimator {
 public:
  explicit FuzzyStepLength(RuleBase base);
  std::string name() const override { return "fuzzy"; }
  const MamdaniEngine& engine() const { return engine_; }

 protected:
  StepLengthEstimate compute(const StepFeatures& step) override;

 private:
  MamdaniEngine engine_;
};

// Weinberg (2002): L = K (a_max - a_min)^(1/4), a the vertical acceleration over the step.
class WeinbergStepLength : public StepLengthEstimator {
 public:
  WeinbergStepLength(double k, double model_std) : k_(k), std_(model_std) {}
  std::string name() const override { return "weinberg"; }

 protected:
  StepLengthEstimate compute(const StepFeatures& step) override;

 private:
  double k_, std_;
};

// Kim et al. (2004): L = K cbrt(mean |a|), mean |a| = strength / period (the mean dynamic
// acceleration magnitude over the step).
class KimStepLength : public StepLengthEstimator {
 public:
  KimStepLength(double k, double model_std) : k_(k), std_(model_std) {}
  std::string name() const override { return "kim"; }

 protected:
  StepLengthEstimate compute(const StepFeatures& step) override;

 private:
  double k_, std_;
};

class ConstantStepLength : public StepLengthEstimator {
 public:
  ConstantStepLength(double length, double model_std) : length_(length), std_(model_std) {}
  std::string name() const override { return "constant"; }

 protected:
  StepLengthEstimate compute(const StepFeatures& step) override;

 private:
  double length_, std_;
};

// For walkers without training walks: L = 0.415 h (f / 1.85 Hz)^0.72 (README, "Baselines"):
// 0.415 h at a normal cadence of 1.85 Hz, and step length ~ speed^0.42 (Grieve), i.e.
// ~ frequency^(0.42 / 0.58) along the preferred speed-cadence curve. Frequency is clamped to
// [1.0, 3.0] Hz (counted).
class HeightStepLength : public StepLengthEstimator {
 public:
  HeightStepLength(double height, double model_std) : height_(height), std_(model_std) {}
  std::string name() const override { return "height"; }
  static constexpr double kLengthPerHeight = 0.415;
  static constexpr double kNormalFrequency = 1.85;  // [Hz]
  static constexpr double kFrequencyExponent = 0.72;

 protected:
  StepLengthEstimate compute(const StepFeatures& step) override;

 private:
  double height_, std_;
};

struct StepLengthConfig {
  std::string model = "fuzzy";  // fuzzy | weinberg | kim | constant | height
  std::string rule_base;        // fuzzy: path of a .yaml or .fll rule base (required)
  // [m] walker height, 0 = not given. fuzzy: the base rescaled from its reference_height by
  // dynamic similarity (scaleForHeight); weinberg, kim, constant: K or the length scaled by
  // height / 1.70 m;
  // height: required.
  double walker_height = 0.0;
  double weinberg_k = 0.4718;      // 1.70 m walker: 0.706 m at 5 m/s^2 peak-to-peak
  double kim_k = 0.604;            // 1.70 m walker: 0.706 m at mean |a| = 1.59 m/s^2
  double constant_length = 0.706;  // [m] 0.415 * 1.70 m
  double model_std = 0.05;         // [m] baselines' per-step error (fuzzy: the base's model_std)
  static constexpr double kReferenceHeight = 1.70;  // [m] walker the baseline defaults are for
};

// The model names accepted by StepLengthConfig::model.
const std::vector<std::string>& stepLengthModelNames();

// Throws std::invalid_argument naming the field, its value and the allowed range, or
// RuleBaseError for a bad rule-base file.
std::unique_ptr<StepLengthEstimator> makeStepLengthEstimator(const StepLengthConfig& config);

}  // namespace pdr_fuzzy
