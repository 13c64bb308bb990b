// Evaluation of the filter on a recorded walk with surveyed waypoints (map frame, metres).
// The filter starts at the first waypoint with an unknown heading; dead reckoning is given the
// best constant start heading (an oracle that knows the waypoints). Errors are measured at the
// later waypoints, at their times (positions interpolated linearly between step ends).
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "pdr_localization/dead_reckoning.h"
#include "pdr_localization/particle_filter.h"

namespace pdr_localization {

struct Waypoint {
  double t = 0.0;  // [s]
  double x = 0.0;  // [m]
  double y = 0.0;  // [m]
};

struct TrackPoint {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
};

struct TraceEvaluation {
  std::vector<double> filter_errors;          // [m] one per waypoint after the first
  std::vector<double> dead_reckoning_errors;  // [m] with the oracle start heading
  double oracle_rotation = 0.0;               // [rad] rotation applied to the dead-reckoning track
  std::vector<TrackPoint> filter_track;       // estimate after each step (first = start)
  // With ParticleFilterConfig::keep_lineage: the filter's smoothed track at the end of the walk
  // (ParticleFilter::smoothedTrack, the same run) and its errors at the later waypoints; empty
  // otherwise.
  std::vector<TrackPoint> smoothed_track;
  std::vector<double> smoothed_errors;
  FilterStats stats;
};

// Position at time t on a track sorted by time (clamped to its ends).
Eigen::Vector2d interpolateTrack(const std::vector<TrackPoint>& track, double t);

// The error [m] at each waypoint after the first (the start) of `track`'s position at the
// waypoint's time (interpolateTrack), in waypoint order: how evaluateTrace scores a track.
std::vector<double> waypointErrors(const std::vector<TrackPoint>& track,
                                   const std::vector<Waypoint>& waypoints);

// The figures of a list of errors printed beside each other: their count, median, 90th
// percentile (percentile) and maximum; NaN for an empty list.
struct ErrorFigures {
  std::size_t n = 0;
  double median = NAN, p90 = NAN, max = NAN;
};
ErrorFigures errorFigures(const std::vector<double>& errors);

// The grid oracleDeadReckoningErrors searches the rotation on [rad]: 0.5 degree.
constexpr double kOracleRotationStep = M_PI / 360.0;

// The rotation (about the first waypoint, on the kOracleRotationStep grid) of the dead-reckoning
// track that minimises the summed squared error at the waypoints, and the errors it gives.
std::vector<double> oracleDeadReckoningErrors(const std::vector<StepInput>& steps,
                                              const std::vector<Waypoint>& waypoints,
                                              double* best_rotation);

// The least-squares scale a (with a free rotation: the similarity z -> a e^{i r} z about the first
// waypoint) of the dead-reckoning track onto the waypoints, |sum conj(z_k) q_k| / sum |z_k|^2 with
// z_k the track and q_k the waypoint offsets at the later waypoints' times: how much longer the
// walk was than the steps say. NaN when the track does not move.
double trackScale(const std::vector<StepInput>& steps, const std::vector<Waypoint>& waypoints);

// start_yaw: NaN = heading unknown (offsets spread over the circle); else the map-frame walking
// direction at the start, taken to hold at the first step (sigma 0.1 rad).
TraceEvaluation evaluateTrace(const std::vector<StepInput>& steps,
                              const std::vector<Waypoint>& waypoints,
                              std::shared_ptr<const MapConstraint> constraint,
                              const ParticleFilterConfig& filter_config,
                              const StepMotionConfig& motion_config, uint64_t seed,
                              double start_sigma = 1.0, double start_yaw = NAN);

double percentile(std::vector<double> values, double q);  // q in [0, 1], linear interpolation

}  // namespace pdr_localization
