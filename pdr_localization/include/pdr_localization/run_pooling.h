// Errors at surveyed points pooled over several runs (walks), per estimate: what ./pdr score-runs
// prints from pdr_offline's errors.csv files. ROS-free.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "pdr_localization/trace_evaluation.h"

namespace pdr_localization {

// One estimate's errors [m] at a run's scored points, in order.
struct EstimateErrors {
  std::string name;  // the errors.csv column: "error", "smoothed_error", "oracle_error"
  std::vector<double> errors;
};

// One run's errors at its surveyed points after the first.
struct WalkErrors {
  std::string name;                       // what messages call the run (its folder)
  std::vector<EstimateErrors> estimates;  // the estimates the run has
  std::size_t points = 0;                 // later surveyed points (errors.csv's rows)
  std::size_t not_scored = 0;             // of those: not scored (waypoint_scoring.h's rule)
};

// One estimate over the runs that have it with at least one scored point.
struct PooledEstimate {
  std::string name;
  std::size_t walks = 0;
  ErrorFigures pooled;             // over all those runs' points together
  double median_of_medians = NAN;  // the median of the runs' own medians
};

// Per estimate, in the order the runs first name them. A run without scored points counts for
// no estimate.
std::vector<PooledEstimate> poolWalks(const std::vector<WalkErrors>& walks);

}  // namespace pdr_localization
