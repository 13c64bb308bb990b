#include "pdr_launch/reference_points.h"

#include <algorithm>
#include <stdexcept>

#include "pdr_localization/io/csv_io.h"

namespace pdr_launch {

std::vector<ReferencePoint> readReferencePoints(const std::string& path) {
  // The waypoint reader of ./pdr offline --waypoints: the same header rules and number syntax
  // (pdr_driver/decimal_number.h), errors naming the file, line and column.
  std::vector<ReferencePoint> out;
  for (const pdr_localization::Waypoint& w : pdr_localization::io::readWaypointCsv(path))
    out.push_back({w.t, Eigen::Vector2d(w.x, w.y)});
  if (out.empty()) throw std::runtime_error(path + ": no rows below the header");
  return out;
}

ReferenceComparison compareWithReference(const std::vector<pdr_localization::TrackPoint>& track,
                                         const std::vector<ReferencePoint>& reference) {
  ReferenceComparison c;
  if (track.empty()) {
    c.before_track = reference.size();
    return c;
  }
  std::vector<double> errors;
  for (const ReferencePoint& r : reference) {
    if (r.t < track.front().t) {
      ++c.before_track;
      continue;
    }
    if (r.t > track.back().t) ++c.after_track;
    const Eigen::Vector2d est = pdr_localization::interpolateTrack(track, r.t);
    const double e = (est - r.p).norm();
    c.errors.push_back({r, est, e});
    errors.push_back(e);
  }
  if (!errors.empty()) {
    c.median = pdr_localization::percentile(errors, 0.5);
    c.p90 = pdr_localization::percentile(errors, 0.9);
    c.max = *std::max_element(errors.begin(), errors.end());
  }
  return c;
}

}  // namespace pdr_launch
