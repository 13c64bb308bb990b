#include "run_scores.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "pdr_driver/ipin_log.h"
#include "pdr_driver/oxiod.h"
#include "pdr_driver/recording_formats.h"
#include "pdr_localization/io/csv_io.h"
#include "run_record.h"

namespace pdr_localization {
namespace offline_tool {
namespace {

constexpr const char* kImuCsv = ".imu.csv";
constexpr const char* kWaypointsCsv = ".waypoints.csv";

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// "2 waypoints" / "1 waypoint".
std::string waypointCount(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " waypoint" : " waypoints");
}

std::string figures(const char* name, const std::vector<double>& errors) {
  const ErrorFigures f = errorFigures(errors);
  char b[160];
  std::snprintf(b, sizeof b, "%s median %.2f m, p90 %.2f m, max %.2f m", name, f.median, f.p90,
                f.max);
  return b;
}

}  // namespace

RunWaypoints::RunWaypoints(const Options& o) {
  std::string sibling;
  if (o.format == "csv" && endsWith(o.input, kImuCsv))
    sibling = o.input.substr(0, o.input.size() - std::string(kImuCsv).size()) + kWaypointsCsv;
  if (!o.waypoints_path.empty()) {
    given_ = true;
    file_ = io::readWaypointCsv(o.waypoints_path);
    source_ = o.waypoints_path;
    return;
  }
  if (o.no_waypoints) return;
  shift_ = o.reading.timeOffset(0.0);
  if (!sibling.empty() && std::filesystem::is_regular_file(sibling)) {
    file_ = io::readWaypointCsv(sibling);
    source_ = sibling + " (beside " + o.input + ")";
    return;
  }
  const pdr_driver::RecordingFormat* f = pdr_driver::findRecordingFormat(o.format);
  if (f == nullptr || (f->options & pdr_driver::kWaypointsOption) == 0) return;
  if (o.format == pdr_driver::kOxiodFormat) {
    const std::string vi = pdr_driver::oxiodViconPath(o.input);
    if (vi.empty() || !std::filesystem::is_regular_file(vi)) {
      std::fprintf(stderr,
                   "pdr_offline: %s: no Vicon file %s beside it: no waypoints to score the run "
                   "at\n",
                   o.input.c_str(), vi.empty() ? "viN.csv (not named imuN.csv)" : vi.c_str());
      return;
    }
    source_ = vi + "'s Vicon track (one a second)";
  } else if (o.format == pdr_driver::kIpinLogFormat) {
    source_ = o.input + "'s POSI lines (east, north of the first)";
  } else {
    source_ = o.input + "'s TYPE_WAYPOINT lines";
  }
  wanted_ = true;
}

std::vector<Waypoint> RunWaypoints::waypoints() const {
  std::vector<Waypoint> out = file_;
  if (wanted_)
    for (const pdr_driver::Waypoint& w : read_) out.push_back({w.t, w.x, w.y});
  for (Waypoint& w : out) w.t += shift_;
  return out;
}

RunTracks runTracks(const std::vector<TrackPoint>& estimate,
                    const std::vector<StampedPose2d>& smoothed,
                    const std::vector<offline::OfflineStep>& steps, double t_begin, double t_end) {
  RunTracks tracks;
  tracks.estimate = estimate;
  for (const StampedPose2d& p : smoothed)
    if (std::isfinite(p.x) && std::isfinite(p.y)) tracks.smoothed.push_back({p.t, p.x, p.y});
  for (const offline::OfflineStep& s : steps) {
    tracks.steps.push_back(s.filterInput());
    tracks.oracle = tracks.oracle && s.heading_valid;
  }
  tracks.t_begin = t_begin;
  tracks.t_end = t_end;
  return tracks;
}

RunScore scoreAndWrite(const Options& o, const RunWaypoints& w, const RunTracks& tracks,
                       const std::string& estimate) {
  const std::vector<Waypoint> waypoints = w.waypoints();
  RunScore s;
  try {
    s = scoreRun(tracks, waypoints);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(w.source() + ": " + e.what());
  }
  CsvTable all(o.out_dir + "/waypoints.csv", "t,x,y");
  for (const Waypoint& p : waypoints) all.row() << p.t << ',' << p.x << ',' << p.y << '\n';
  all.close();
  const bool smoothed = !tracks.smoothed.empty();
  CsvTable errors(o.out_dir + "/errors.csv",
                  smoothed ? "t,x,y,scored,estimate_x,estimate_y,error,oracle_error,smoothed_x,"
                             "smoothed_y,smoothed_error"
                           : "t,x,y,scored,estimate_x,estimate_y,error,oracle_error");
  for (const ScoredWaypoint& p : s.later) {
    std::ostream& r = errors.row();
    r << p.waypoint.t << ',' << p.waypoint.x << ',' << p.waypoint.y << ',' << (p.scored ? 1 : 0)
      << ',' << p.estimate.x() << ',' << p.estimate.y() << ',' << p.error << ',' << p.oracle_error;
    if (smoothed) r << ',' << p.smoothed.x() << ',' << p.smoothed.y() << ',' << p.smoothed_error;
    r << '\n';
  }
  errors.close();

  std::fprintf(stderr, "pdr_offline: %s from %s; the first (t = %.3f s) is the start\n",
               waypointCount(waypoints.size()).c_str(), w.source().c_str(), s.start.t);
  if (s.start_outside != 0.0)
    std::fprintf(stderr, "pdr_offline: the first waypoint (the start) is %.3f s %s the %s sample\n",
                 std::abs(s.start_outside), s.start_outside < 0.0 ? "before" : "after",
                 s.start_outside < 0.0 ? "first" : "last");
  const std::string span = spanText(s.split, {tracks.t_begin, tracks.t_end});
  if (!span.empty()) std::fprintf(stderr, "pdr_offline: %s\n", span.c_str());
  if (s.errors.empty()) {
    std::fprintf(stderr,
                 "pdr_offline: nothing scored: no waypoint after the first lies within %.0f s "
                 "of the recording's time span\n",
                 kSpanTolerance);
    return s;
  }
  std::string line =
      "errors at " + waypointCount(s.errors.size()) + ": " + figures(estimate.c_str(), s.errors);
  if (smoothed) line += "; " + figures("smoothed", s.smoothed_errors);
  if (!s.oracle_errors.empty()) {
    char rotation[96];
    std::snprintf(rotation, sizeof rotation,
                  "dead reckoning with the oracle rotation (%.1f deg, fitted to the waypoints)",
                  s.oracle_rotation * 180.0 / M_PI);
    line += "; " + figures(rotation, s.oracle_errors);
  } else {
    line += "; no oracle dead reckoning (steps without a heading)";
  }
  std::fprintf(stderr, "pdr_offline: %s -> %s/errors.csv\n", line.c_str(), o.out_dir.c_str());
  return s;
}

}  // namespace offline_tool
}  // namespace pdr_localization
