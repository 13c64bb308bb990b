#include "pdr_localization/waypoint_scoring.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace pdr_localization {
namespace {

// "2 waypoints" / "1 waypoint".
std::string count(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " waypoint" : " waypoints");
}

}  // namespace

SpanSplit splitBySpan(const std::vector<Waypoint>& waypoints, const TimeSpan& span) {
  SpanSplit split;
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    const Waypoint& w = waypoints[k];
    if (k == 0 || span.scores(w.t)) {
      split.scored.push_back(w);
      split.held += k > 0 && span.outside(w.t) != 0.0;
    } else {
      (w.t < span.begin ? split.before : split.after).push_back(w);
    }
  }
  return split;
}

std::string spanText(const SpanSplit& split, const TimeSpan& span) {
  char text[160];
  std::string out;
  const std::size_t left = split.before.size() + split.after.size();
  if (left > 0) {
    std::snprintf(text, sizeof text,
                  " more than %.0f s outside the recording's time span [%.3f, %.3f] s not scored "
                  "(%zu before it, %zu after it):",
                  kSpanTolerance, span.begin, span.end, split.before.size(), split.after.size());
    out = count(left) + text;
    for (const auto* side : {&split.before, &split.after})
      for (const Waypoint& w : *side) {
        std::snprintf(text, sizeof text, " t = %.3f", w.t);
        out += text;
      }
  }
  if (split.held > 0) {
    std::snprintf(text, sizeof text,
                  " within %.0f s outside %s scored with the track held at its ends",
                  kSpanTolerance, left > 0 ? "it" : "the recording's time span");
    out += (left > 0 ? "; " : "") + std::to_string(split.held) + text;
  }
  return out;
}

RunScore scoreRun(const RunTracks& tracks, const std::vector<Waypoint>& waypoints) {
  if (waypoints.empty()) throw std::invalid_argument("scoreRun: no waypoints");
  if (tracks.estimate.empty()) throw std::invalid_argument("scoreRun: no estimate");
  for (std::size_t k = 1; k < waypoints.size(); ++k)
    if (waypoints[k].t < waypoints[k - 1].t)
      throw std::invalid_argument("scoreRun: waypoint " + std::to_string(k + 1) +
                                  " is earlier than the one before it");
  const TimeSpan span{tracks.t_begin, tracks.t_end};
  RunScore score;
  score.start = waypoints.front();
  score.start_outside = span.outside(score.start.t);
  score.split = splitBySpan(waypoints, span);
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    ScoredWaypoint w;
    w.waypoint = waypoints[k];
    w.outside = span.outside(w.waypoint.t);
    w.scored = span.scores(w.waypoint.t);
    score.later.push_back(w);
  }
  // The start and the scored waypoints: what trace_evaluation's functions score.
  const std::vector<Waypoint>& scored = score.split.scored;
  if (tracks.oracle && scored.size() >= 2)
    score.oracle_errors = oracleDeadReckoningErrors(tracks.steps, scored, &score.oracle_rotation);
  // Each scored waypoint's positions on the tracks (held at their ends outside them: a point
  // within the tolerance outside the span) and their errors, as waypointErrors has them.
  auto errorAt = [](const Waypoint& w, const Eigen::Vector2d& p) {
    return std::hypot(p.x() - w.x, p.y() - w.y);
  };
  std::size_t j = 0;  // the scored waypoint's index in the oracle's errors
  for (ScoredWaypoint& w : score.later) {
    if (!w.scored) continue;
    w.estimate = interpolateTrack(tracks.estimate, w.waypoint.t);
    w.error = errorAt(w.waypoint, w.estimate);
    score.errors.push_back(w.error);
    if (!tracks.smoothed.empty()) {
      w.smoothed = interpolateTrack(tracks.smoothed, w.waypoint.t);
      w.smoothed_error = errorAt(w.waypoint, w.smoothed);
      score.smoothed_errors.push_back(w.smoothed_error);
    }
    if (!score.oracle_errors.empty()) w.oracle_error = score.oracle_errors[j];
    ++j;
  }
  return score;
}

}  // namespace pdr_localization
