// A two-input, one-output Mamdani rule base in the layout of the paper's Figure 12: rows are the
// step-frequency terms, columns the acceleration-strength terms, cells the step-length terms.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "pdr_fuzzy/membership_function.h"

namespace pdr_fuzzy {

struct Term {
  std::string name;
  MembershipFunction mf;
};

// A linguistic variable over the universe [min, max] (in `unit`).
struct Variable {
  std::string name;
  std::string unit;
  double min = 0.0;
  double max = 0.0;
  std::vector<Term> terms;

  // Index of the term called `term_name`, -1 when there is none.
  int findTerm(const std::string& term_name) const;
};

struct RuleBase {
  std::string name;
  std::string description;
  Variable frequency;  // input 1: step frequency [Hz]
  Variable strength;   // input 2: acceleration strength [m/s]
  Variable length;     // output: step length [m]
  // rules[i][j]: index of the output term for frequency term i and strength term j; kNoRule
  // leaves the cell empty.
  std::vector<std::vector<int>> rules;
  // Samples of the midpoint rule used for the centroid when an output term is a gaussian
  // (piecewise-linear outputs are integrated exactly and ignore it).
  int centroid_resolution = 1000;
  // [m] standard deviation of one step's length error (the estimator's variance floor).
  double model_std = 0.05;
  // [m] body height of the walker the base is designed or tuned for; 0 when unknown. Given a
  // walker height, the estimator rescales the base to it by dynamic similarity (scaleForHeight).
  double reference_height = 0.0;

  static constexpr int kNoRule = -1;
};

// Checks names, universes, terms and the table shape; throws std::invalid_argument naming the
// field. (The coverage of the input space is checked by MamdaniEngine, which needs evaluation.)
void validateRuleBase(const RuleBase& base);

// Multiplies every output term's parameters and the output universe by `factor` (> 0).
void scaleOutput(RuleBase* base, double factor);

// Multiplies every input term's parameters and the input's universe by `factor` (> 0).
void scaleInput(Variable* input, double factor);

// Rescales a base made for a walker of height `base->reference_height` to a walker of height
// `height` [m] by dynamic similarity (geometrically similar walkers walking at the same Froude
// number, v^2 / (g l), make the same motion in units of their leg length l and of sqrt(l / g)):
// with r = height / reference_height, lengths scale by r, step frequencies by 1 / sqrt(r) and the
// strength (an acceleration, which scales as g, times a step duration) by sqrt(r). A base that
// encodes the inverted pendulum for one leg length then encodes it for every leg length.
// Sets reference_height = height and scales model_std by r. Throws std::invalid_argument when the
// base has no reference height or `height` is not > 0.
void scaleForHeight(RuleBase* base, double height);

// An error in a rule-base file: the message names the file, line and field.
class RuleBaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pdr_fuzzy
