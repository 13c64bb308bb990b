// A run's estimate scored at the recording's surveyed waypoints, as pdr_localize_trace scores it
// (trace_evaluation.h): the first waypoint is the start, the later ones are scored by the
// estimate interpolated at their times, beside dead reckoning rotated by the oracle (the best
// constant rotation about the first waypoint, which knows the waypoints). Only the recording's
// time span holds an estimate: a later waypoint outside it is counted and not scored. ROS-free.
// Units: time [s] in the run's time base, positions [m] in the waypoints' frame.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <vector>

#include "pdr_localization/motion_model.h"
#include "pdr_localization/trace_evaluation.h"

namespace pdr_localization {

struct RunTracks {
  std::vector<TrackPoint> estimate;  // the run's estimate (poses.csv's rows), sorted by t
  std::vector<TrackPoint> smoothed;  // the smoothed track (--smooth); empty: none
  // The steps dead reckoning integrates with the oracle's rotation; empty, or `oracle` false:
  // no oracle (the steps have no heading).
  std::vector<StepInput> steps;
  bool oracle = true;
  double t_begin = 0.0, t_end = 0.0;  // the recording's time span (its first and last sample)
};

// One waypoint after the first, as scored.
struct ScoredWaypoint {
  Waypoint waypoint;
  bool in_span = false;  // false: outside the recording's time span, not scored (NaN below)
  Eigen::Vector2d estimate{NAN, NAN}, smoothed{NAN, NAN};        // the tracks at its time
  double error = NAN, smoothed_error = NAN, oracle_error = NAN;  // [m]
};

struct RunScore {
  Waypoint start;                               // the first waypoint
  bool start_in_span = false;                   // the first waypoint lies in the recording's span
  std::vector<ScoredWaypoint> later;            // every waypoint after the first, in order
  std::size_t before_span = 0, after_span = 0;  // of `later`: outside the span, not scored
  // The errors of the scored waypoints (those of `later` in the span), in order.
  std::vector<double> errors, smoothed_errors, oracle_errors;
  double oracle_rotation = NAN;  // [rad] the rotation of the oracle's dead reckoning
};

// Scores `tracks` at `waypoints` (sorted by t; at least one). The oracle's dead reckoning starts
// at the first waypoint and is fitted to the scored ones (oracleDeadReckoningErrors). Throws
// std::invalid_argument without waypoints or estimate, or with waypoints out of time order.
RunScore scoreRun(const RunTracks& tracks, const std::vector<Waypoint>& waypoints);

}  // namespace pdr_localization
