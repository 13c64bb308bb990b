// Mamdani (max-min) inference for two inputs and one output with centroid defuzzification.
//
//   firing strength of rule (i, j) = min(mu_freq_i(f), mu_str_j(s))          (AND = min)
//   activation of output term k    = max over the rules concluding k         (aggregation = max)
//   output set                     = max_k min(activation_k, mu_len_k(y))    (implication = min)
//   value                          = integral(y mu(y)) / integral(mu(y)) over the output universe
//
// The centroid is exact when every output term is piecewise linear (triangle, trapezoid): the
// output set is cut at every vertex and clip crossing, the upper envelope of the (then linear)
// clipped terms is traced on each interval, and each linear piece is integrated in closed form.
// With a gaussian output term the centroid is the midpoint rule with `centroid_resolution`
// samples over the output universe. Evaluation allocates nothing (buffers sized at load).
#pragma once

#include <cstdint>
#include <vector>

#include "pdr_fuzzy/rule_base.h"

namespace pdr_fuzzy {

struct FuzzyOutput {
  double value = 0.0;              // [output unit]; NaN when no rule fired
  bool fired = false;              // false when no rule fired (only for NaN inputs after the
                                   // load-time coverage check)
  bool frequency_clamped = false;  // the input was outside its universe and was clamped
  bool strength_clamped = false;
};

struct EngineCounters {
  std::uint64_t evaluations = 0;
  std::uint64_t frequency_clamped = 0;
  std::uint64_t strength_clamped = 0;
  std::uint64_t no_rule_fired = 0;
};

class MamdaniEngine {
 public:
  // Validates the base (validateRuleBase) and checks that every input combination inside the
  // universes fires at least one rule; throws std::invalid_argument naming the field or the
  // uncovered region.
  explicit MamdaniEngine(RuleBase base);

  // Not thread-safe: uses the engine's scratch buffers and counters.
  FuzzyOutput evaluate(double frequency, double strength);

  // Activation of output term k in the last evaluation.
  double activation(int k) const { return activation_[k]; }
  bool exactCentroid() const { return exact_; }
  const RuleBase& ruleBase() const { return base_; }
  const EngineCounters& counters() const { return counters_; }
  void resetCounters() { counters_ = EngineCounters(); }

 private:
  void checkCoverage() const;
  double centroidExact(bool* nonzero);
  double centroidSampled(bool* nonzero);

  RuleBase base_;
  bool exact_ = true;
  EngineCounters counters_;
  // Scratch buffers (sized at load).
  std::vector<double> mu_frequency_, mu_strength_, activation_;
  std::vector<double> breakpoints_, line_value_, line_slope_;
  std::vector<int> active_;  // output terms with a non-zero activation (centroidExact)
};

}  // namespace pdr_fuzzy
