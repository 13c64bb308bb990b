// Positions known from elsewhere (surveyed waypoints, a simulator's truth) and the error of the
// estimated track at their times, for `./pdr report --reference`. ROS-free.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "pdr_localization/trace_evaluation.h"

namespace pdr_launch {

struct ReferencePoint {
  double t = 0.0;                               // [s], the recording's time base
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  // [m] map frame
};

// A CSV whose header names t, x and y (any order; other columns ignored): the layout of
// `./pdr import --waypoints-out`, of the site-1 data set's waypoints.csv and of
// `./pdr simulate --truth`, read as ./pdr offline --waypoints reads it
// (pdr_localization::io::readWaypointCsv: decimal numbers only, pdr_driver/decimal_number.h).
// Throws std::runtime_error naming the file, line and column.
std::vector<ReferencePoint> readReferencePoints(const std::string& path);

struct ReferenceError {
  ReferencePoint reference;
  Eigen::Vector2d estimate = Eigen::Vector2d::Zero();
  double error = 0.0;  // [m]
};

struct ReferenceComparison {
  std::vector<ReferenceError> errors;  // one per point from the first estimate on
  std::size_t before_track = 0;        // points earlier than the first estimate (not compared)
  std::size_t after_track = 0;         // points later than the last estimate (compared with it)
  double median = 0.0, p90 = 0.0, max = 0.0;  // [m] of errors (0 when there are none)
};

// The track (times ascending) is linear between its points and holds its last point after its
// end (a pose changes only at a step): pdr_localization::interpolateTrack.
ReferenceComparison compareWithReference(const std::vector<pdr_localization::TrackPoint>& track,
                                         const std::vector<ReferencePoint>& reference);

}  // namespace pdr_launch
