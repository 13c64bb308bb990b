// Per-walker tuning of a rule base from walks of known distance ("for every subject, the fuzzy
// logic design needs to be adjusted from the testing data"): a damped Gauss-Newton
// (Levenberg-Marquardt) least-squares fit of the output term centres, and optionally of the
// input term centres, minimising the walks' distance errors.
#pragma once

#include <string>
#include <vector>

#include "pdr_fuzzy/rule_base.h"
#include "pdr_fuzzy/step_length_estimator.h"

namespace pdr_fuzzy {

struct Walk {
  std::string name;  // for reports (e.g. the file name)
  std::vector<StepFeatures> steps;
  double distance = 0.0;  // [m] true walked distance
};

struct TuningOptions {
  // One common factor of every output term (the walker's overall step scale, what a few walks
  // determine best); no prior on it.
  bool fit_output_scale = true;
  // One common translation of every output term (and of the output universe), held near 0 by
  // the prior like the term shifts: with the scale, an affine correction L' = (1 + s) L + o of
  // the base. The scale alone carries a correction measured on long steps proportionally to
  // short ones; where the strength has a part that does not grow with the step (heel-strike
  // impacts, sensor noise), short steps need less of it.
  bool fit_output_offset = true;
  bool fit_output_centres = true;  // translate each output term
  bool fit_input_centres = false;  // translate each input term (vertices on a universe bound stay)
  // Before fitting, give every non-empty cell its own output term (a copy of the cell's term,
  // named FREQUENCYTERM_STRENGTHTERM), so cells that shared a term can move apart. More
  // freedom: needs walks that cover the cells; the prior holds the cells no walk reaches.
  bool split_cells = false;
  // [m of distance per m of shift] weight of the residuals that keep each shift near 0: they
  // make the problem well posed with fewer walks than parameters and leave terms no step
  // touches where they are.
  double prior_weight = 1.0;
  int max_iterations = 100;
  // [m] lower bound of the per-step model_std written into the tuned base.
  double min_model_std = 0.02;
};

struct WalkResult {
  std::string name;
  size_t steps = 0;
  double distance = 0.0;   // [m] true
  double estimated = 0.0;  // [m] sum of the estimated step lengths
  double error() const { return estimated - distance; }
};

struct TuningReport {
  std::vector<WalkResult> before, after;
  double rms_before = 0.0, rms_after = 0.0;  // [m] RMS of the distance errors
  int iterations = 0;
  int parameters = 0;
  double model_std = 0.0;  // [m] written into the tuned base
};

// The base with one output term per non-empty cell (see TuningOptions::split_cells).
RuleBase splitCells(const RuleBase& base);

// Distance of each walk under `base` (sum of the fuzzy step lengths; invalid steps count 0 and
// are reported by the estimator counters).
std::vector<WalkResult> evaluateWalks(const RuleBase& base, const std::vector<Walk>& walks);

// Returns the tuned base (name and description updated) and fills `report`. Throws
// std::invalid_argument for empty walks, non-positive distances or invalid options.
RuleBase tuneRuleBase(const RuleBase& initial, const std::vector<Walk>& walks,
                      const TuningOptions& options, TuningReport* report);

// Fit of a baseline model's single constant (weinberg_k, kim_k, constant_length, or for the
// height model the walker height): every baseline is proportional to its constant, so the fit is
// the linear least squares D_w ~ c G_w over the walks.
struct BaselineFit {
  StepLengthConfig fitted;  // the start config with the constant replaced (walker_height 0 for
                            // weinberg, kim and constant: the constant absorbs the height)
  double value = 0.0;       // the fitted constant
  std::vector<WalkResult> before, after;
  double rms_before = 0.0, rms_after = 0.0;
};
// Throws std::invalid_argument for the fuzzy model (use tuneRuleBase) or bad walks/config.
BaselineFit fitBaseline(const StepLengthConfig& start, const std::vector<Walk>& walks);

}  // namespace pdr_fuzzy
