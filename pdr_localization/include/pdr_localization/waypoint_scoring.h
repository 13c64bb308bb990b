// A run's estimate scored at the recording's surveyed waypoints, as pdr_localize_trace scores it
// (trace_evaluation.h): the first waypoint is the start, the later ones are scored by the
// estimate interpolated at their times, beside dead reckoning rotated by the oracle (the best
// constant rotation about the first waypoint, which knows the waypoints). Which later waypoints
// are scored is one rule (TimeSpan, kSpanTolerance), the same in pdr_offline,
// pdr_localize_trace and pdr_fit_building. ROS-free.
// Units: time [s] in the run's time base, positions [m] in the waypoints' frame.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "pdr_localization/motion_model.h"
#include "pdr_localization/trace_evaluation.h"

namespace pdr_localization {

// [s] The rule for a surveyed point outside the recording's time span (its first to its last
// sample): at most this far outside, the point is scored with the tracks held at that end (a
// surveyor's click a little before the recording started or after it stopped: 114 of site 1's
// 742 points, by at most 0.33 s); further outside it is not scored, and is counted and named
// (pdr_fit_building refuses it instead: for a fit it is a clock or unit mismatch).
constexpr double kSpanTolerance = 1.0;

// A recording's time span [s] and where a time lies against it.
struct TimeSpan {
  double begin = 0.0, end = 0.0;
  // [s] how far t lies outside the span: < 0 before its begin, > 0 after its end, 0 inside.
  double outside(double t) const { return t < begin ? t - begin : t > end ? t - end : 0.0; }
  // Whether a surveyed point at t is scored: at most kSpanTolerance outside.
  bool scores(double t) const { return std::abs(outside(t)) <= kSpanTolerance; }
};

// The later waypoints (after the first, the start) against a span: which are scored.
struct SpanSplit {
  std::vector<Waypoint> scored;         // the start, then the later waypoints scored
  std::size_t held = 0;                 // of those: outside the span, within the tolerance
  std::vector<Waypoint> before, after;  // the later ones not scored: beyond the tolerance
};
// `waypoints` in time order (not checked here); empty gives an empty split.
SpanSplit splitBySpan(const std::vector<Waypoint>& waypoints, const TimeSpan& span);

// The tools' line about the waypoints a split leaves out and holds, e.g. "1 waypoint more than
// 1 s outside the recording's time span [100.000, 124.990] s not scored (0 before it, 1 after
// it): t = 126.500" and "; 2 within 1 s outside it scored with the track held at its ends";
// empty when every later waypoint lies in the span.
std::string spanText(const SpanSplit& split, const TimeSpan& span);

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
  double outside = 0.0;  // [s] TimeSpan::outside: 0 in the recording's span
  bool scored = false;   // false: more than kSpanTolerance outside the span (NaN below)
  Eigen::Vector2d estimate{NAN, NAN}, smoothed{NAN, NAN};        // the tracks at its time
  double error = NAN, smoothed_error = NAN, oracle_error = NAN;  // [m]
};

struct RunScore {
  Waypoint start;                     // the first waypoint
  double start_outside = 0.0;         // [s] TimeSpan::outside of the start
  std::vector<ScoredWaypoint> later;  // every waypoint after the first, in order
  SpanSplit split;                    // the rule on `later`: held, and not scored on each side
  // The errors of the scored waypoints (those of `later` with `scored`), in order.
  std::vector<double> errors, smoothed_errors, oracle_errors;
  double oracle_rotation = NAN;  // [rad] the rotation of the oracle's dead reckoning
};

// Scores `tracks` at `waypoints` (sorted by t; at least one) under the span rule. The oracle's
// dead reckoning starts at the first waypoint and is fitted to the scored ones
// (oracleDeadReckoningErrors). Throws std::invalid_argument without waypoints or estimate, or
// with waypoints out of time order.
RunScore scoreRun(const RunTracks& tracks, const std::vector<Waypoint>& waypoints);

}  // namespace pdr_localization
