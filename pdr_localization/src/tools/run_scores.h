// pdr_offline's surveyed waypoints and the run scored at them: where the waypoints come from
// (--waypoints FILE, the recording's own as its read gives them, or a site-1 layout's
// <id>.waypoints.csv beside <id>.imu.csv), waypoints.csv, errors.csv and the summary line
// (waypoint_scoring.h scores). Errors throw std::runtime_error naming the file.
#pragma once

#include <string>
#include <vector>

#include "offline_options.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_localization/offline/offline_runner.h"
#include "pdr_localization/waypoint_scoring.h"

namespace pdr_localization {
namespace offline_tool {

// Where the run's waypoints come from, decided before the input is read.
class RunWaypoints {
 public:
  // --waypoints FILE read (a bad row names the file, the line and the column), or a csv input
  // <id>.imu.csv's <id>.waypoints.csv beside it; else, unless --no-waypoints, the recording's
  // own are to be read with it (recordingWanted) when its format has them.
  explicit RunWaypoints(const Options& o);

  // Where the recording's read puts its waypoints (null: not to be read). An OxIOD sequence
  // without its viN.csv has none (said on stderr).
  std::vector<pdr_driver::Waypoint>* recordingWanted() { return wanted_ ? &read_ : nullptr; }

  // The waypoints (after the read), in the run's time base (the recording's own moved by
  // --time-offset as its samples are); empty: none. What they are and
  // where they came from: source().
  std::vector<Waypoint> waypoints() const;
  const std::string& source() const { return source_; }
  // They were given (--waypoints): an error, not a note, when none can be scored.
  bool given() const { return given_; }

 private:
  std::vector<Waypoint> file_;
  std::vector<pdr_driver::Waypoint> read_;
  // [s] what the recording's own waypoints (read with it, or beside it) are moved by: the
  // samples' --time-offset; --waypoints is in the run's time base already.
  double shift_ = 0.0;
  bool wanted_ = false, given_ = false;
  std::string source_;
};

// The tracks the run is scored by: poses.csv's rows (`estimate`), the smoothed track, the steps.
// Without a heading on every step there is no oracle (said in the summary).
RunTracks runTracks(const std::vector<TrackPoint>& estimate,
                    const std::vector<StampedPose2d>& smoothed,
                    const std::vector<offline::OfflineStep>& steps, double t_begin, double t_end);

// Scores the run: DIR/waypoints.csv (t,x,y, every waypoint), DIR/errors.csv (one row per
// waypoint after the first) and the summary on stderr. `estimate`: what poses.csv holds
// ("filter", "dead reckoning"). Throws std::runtime_error naming the file that cannot be
// written, or the waypoints' source when they are out of time order.
RunScore scoreAndWrite(const Options& o, const RunWaypoints& w, const RunTracks& tracks,
                       const std::string& estimate);

}  // namespace offline_tool
}  // namespace pdr_localization
