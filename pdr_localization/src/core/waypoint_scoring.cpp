#include "pdr_localization/waypoint_scoring.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pdr_localization {

RunScore scoreRun(const RunTracks& tracks, const std::vector<Waypoint>& waypoints) {
  if (waypoints.empty()) throw std::invalid_argument("scoreRun: no waypoints");
  if (tracks.estimate.empty()) throw std::invalid_argument("scoreRun: no estimate");
  for (std::size_t k = 1; k < waypoints.size(); ++k)
    if (waypoints[k].t < waypoints[k - 1].t)
      throw std::invalid_argument("scoreRun: waypoint " + std::to_string(k + 1) +
                                  " is earlier than the one before it");
  auto inSpan = [&](double t) { return t >= tracks.t_begin && t <= tracks.t_end; };
  RunScore score;
  score.start = waypoints.front();
  score.start_in_span = inSpan(score.start.t);
  // The start and the scored waypoints: what trace_evaluation's functions score.
  std::vector<Waypoint> scored{score.start};
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    ScoredWaypoint w;
    w.waypoint = waypoints[k];
    w.in_span = inSpan(w.waypoint.t);
    if (w.in_span) {
      scored.push_back(w.waypoint);
    } else if (w.waypoint.t < tracks.t_begin) {
      ++score.before_span;
    } else {
      ++score.after_span;
    }
    score.later.push_back(w);
  }
  if (tracks.oracle && scored.size() >= 2)
    score.oracle_errors = oracleDeadReckoningErrors(tracks.steps, scored, &score.oracle_rotation);
  // Each scored waypoint's positions on the tracks and their errors (as waypointErrors has them).
  auto errorAt = [](const Waypoint& w, const Eigen::Vector2d& p) {
    return std::hypot(p.x() - w.x, p.y() - w.y);
  };
  std::size_t j = 0;  // the scored waypoint's index in the oracle's errors
  for (ScoredWaypoint& w : score.later) {
    if (!w.in_span) continue;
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
