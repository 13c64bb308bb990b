#include "pdr_fuzzy/step_length_estimator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pdr_fuzzy/rule_base_io.h"

namespace pdr_fuzzy {

namespace {

StepLengthEstimate invalid() {
  StepLengthEstimate e;
  e.length = std::nan("");
  e.variance = std::nan("");
  return e;
}

bool finiteNonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

StepLengthEstimate StepLengthEstimator::estimate(const StepFeatures& s) {
  ++counters_.steps;
  const bool ok = std::isfinite(s.frequency) && s.frequency > 0.0 &&
                  finiteNonNegative(s.strength) && finiteNonNegative(s.vertical_p2p) &&
                  finiteNonNegative(s.period) && finiteNonNegative(s.frequency_variance) &&
                  finiteNonNegative(s.strength_variance);
  if (!ok) {
    ++counters_.invalid_inputs;
    return invalid();
  }
  StepLengthEstimate e = compute(s);
  if (e.out_of_range) ++counters_.out_of_range;
  return e;
}

FuzzyStepLength::FuzzyStepLength(RuleBase base) : engine_(std::move(base)) {}

StepLengthEstimate FuzzyStepLength::compute(const StepFeatures& s) {
  const FuzzyOutput o = engine_.evaluate(s.frequency, s.strength);
  StepLengthEstimate e;
  e.out_of_range = o.frequency_clamped || o.strength_clamped;
  if (!o.fired) {
    ++counters_.no_rule_fired;
    StepLengthEstimate bad = invalid();
    bad.out_of_range = e.out_of_range;
    return bad;
  }
  e.valid = true;
  e.length = o.value;
  const double sd = engine_.ruleBase().model_std;
  e.variance = sd * sd;
  // Input variances through the local slopes (central differences over 1/1000 of a universe).
  const RuleBase& b = engine_.ruleBase();
  auto slope = [this](double f0, double s0, double f1, double s1, double h) {
    const FuzzyOutput hi = engine_.evaluate(f1, s1), lo = engine_.evaluate(f0, s0);
    return (hi.value - lo.value) / h;
  };
  if (s.frequency_variance > 0.0 && !o.frequency_clamped) {
    const double h = 1e-3 * (b.frequency.max - b.frequency.min);
    const double f0 = std::max(b.frequency.min, s.frequency - h);
    const double f1 = std::min(b.frequency.max, s.frequency + h);
    const double d = slope(f0, s.strength, f1, s.strength, f1 - f0);
    e.variance += d * d * s.frequency_variance;
  }
  if (s.strength_variance > 0.0 && !o.strength_clamped) {
    const double h = 1e-3 * (b.strength.max - b.strength.min);
    const double s0 = std::max(b.strength.min, s.strength - h);
    const double s1 = std::min(b.strength.max, s.strength + h);
    const double d = slope(s.frequency, s0, s.frequency, s1, s1 - s0);
    e.variance += d * d * s.strength_variance;
  }
  return e;
}

StepLengthEstimate WeinbergStepLength::compute(const StepFeatures& s) {
  StepLengthEstimate e;
  e.valid = true;
  e.length = k_ * std::pow(s.vertical_p2p, 0.25);
  e.variance = std_ * std_;
  return e;
}

StepLengthEstimate KimStepLength::compute(const StepFeatures& s) {
  StepLengthEstimate e;
  const double period = s.period > 0.0 ? s.period : 1.0 / s.frequency;
  const double mean_abs = s.strength / period;
  e.valid = true;
  e.length = k_ * std::cbrt(mean_abs);
  e.variance = std_ * std_;
  if (s.strength > 0.0) {
    // dL/dS = L / (3 S); the period's own error is not modelled.
    const double d = e.length / (3.0 * s.strength);
    e.variance += d * d * s.strength_variance;
  }
  return e;
}

StepLengthEstimate ConstantStepLength::compute(const StepFeatures&) {
  StepLengthEstimate e;
  e.valid = true;
  e.length = length_;
  e.variance = std_ * std_;
  return e;
}

StepLengthEstimate HeightStepLength::compute(const StepFeatures& s) {
  StepLengthEstimate e;
  double f = s.frequency;
  if (f < 1.0 || f > 3.0) {
    f = std::min(std::max(f, 1.0), 3.0);
    e.out_of_range = true;
  }
  e.valid = true;
  e.length = kLengthPerHeight * height_ * std::pow(f / kNormalFrequency, kFrequencyExponent);
  e.variance = std_ * std_;
  if (!e.out_of_range) {
    const double d = kFrequencyExponent * e.length / f;
    e.variance += d * d * s.frequency_variance;
  }
  return e;
}

const std::vector<std::string>& stepLengthModelNames() {
  static const std::vector<std::string> names{"fuzzy", "weinberg", "kim", "constant", "height"};
  return names;
}

std::unique_ptr<StepLengthEstimator> makeStepLengthEstimator(const StepLengthConfig& c) {
  auto positive = [](const char* field, double v, double lo, double hi) {
    if (!(std::isfinite(v) && v >= lo && v <= hi)) {
      std::ostringstream m;
      m << field << " = " << v << " is outside [" << lo << ", " << hi << "]";
      throw std::invalid_argument(m.str());
    }
  };
  if (c.walker_height != 0.0) positive("walker_height [m]", c.walker_height, 0.5, 2.5);
  positive("model_std [m]", c.model_std, 0.0, 1.0);
  const double scale =
      c.walker_height > 0.0 ? c.walker_height / StepLengthConfig::kReferenceHeight : 1.0;
  if (c.model == "fuzzy") {
    if (c.rule_base.empty()) {
      throw std::invalid_argument("rule_base is empty: the fuzzy model needs a rule-base file");
    }
    RuleBase base = loadRuleBase(c.rule_base);
    if (c.walker_height > 0.0) {
      if (base.reference_height <= 0.0) {
        throw std::invalid_argument("walker_height = " + std::to_string(c.walker_height) +
                                    " given but rule base '" + c.rule_base +
                                    "' has no reference_height to scale from");
      }
      scaleForHeight(&base, c.walker_height);
    }
    return std::make_unique<FuzzyStepLength>(std::move(base));
  }
  if (c.model == "weinberg") {
    positive("weinberg_k", c.weinberg_k, 0.01, 2.0);
    return std::make_unique<WeinbergStepLength>(c.weinberg_k * scale, c.model_std);
  }
  if (c.model == "kim") {
    positive("kim_k", c.kim_k, 0.01, 2.0);
    return std::make_unique<KimStepLength>(c.kim_k * scale, c.model_std);
  }
  if (c.model == "constant") {
    positive("constant_length [m]", c.constant_length, 0.05, 2.0);
    return std::make_unique<ConstantStepLength>(c.constant_length * scale, c.model_std);
  }
  if (c.model == "height") {
    if (c.walker_height <= 0.0) {
      throw std::invalid_argument("model 'height' needs walker_height in [0.5, 2.5] m");
    }
    return std::make_unique<HeightStepLength>(c.walker_height, c.model_std);
  }
  throw std::invalid_argument("model = '" + c.model +
                              "' is not one of fuzzy, weinberg, kim, constant, height");
}

}  // namespace pdr_fuzzy
