// pdr_offline's outputs besides the tables and the bag: trajectory.png, the summary on stderr,
// the stale files of an earlier run, and the progress bar.
#pragma once

#include <unistd.h>

#include <Eigen/Core>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "offline_options.h"
#include "pdr_localization/offline/offline_runner.h"
#include "pdr_localization/waypoint_scoring.h"

namespace pdr_localization {
namespace offline_tool {

// trajectory.png: over the map (the part of it within 5 m of what is drawn), or over a blank
// grid around the paths without one; the particles at the snapshots in darkening shades, dead
// reckoning (blue), the estimate (red), the smoothed track (violet, --smooth), and with `score`
// the surveyed waypoints (teal dots, the start ringed), each scored one joined to the estimate
// at its time by a thin dark line (its error).
void writeTrajectoryPng(const std::string& path, const OccupancyGrid* map,
                        const std::vector<Eigen::Vector2d>& estimate_path,
                        const std::vector<Eigen::Vector2d>& dr_path,
                        const std::vector<std::vector<Eigen::Vector2d>>& snapshots,
                        const std::vector<Eigen::Vector2d>& smoothed_path,
                        const RunScore* score = nullptr);

// The run's counters on stderr.
void printSummary(const offline::OfflineRunner& runner, std::size_t n, const std::string& out_dir);

// Removes the outputs of an earlier run into the same folder that this run does not write (they
// would be taken for this run's), and says so; throws when one cannot be removed.
void removeStaleOutputs(const Options& o);
// One of them, DIR/FILE, when it is there.
void removeStaleOutput(const std::string& dir, const char* file);

// The progress bar on a terminal (nothing otherwise).
class ProgressBar {
 public:
  ProgressBar() : tty_(isatty(STDERR_FILENO)) {}
  void show(double fraction) {
    if (!tty_) return;
    const int pc = static_cast<int>(100.0 * fraction);
    if (pc == last_percent_) return;
    last_percent_ = pc;
    const int bar = pc * 40 / 100;
    std::fprintf(stderr, "\rpdr_offline [%.*s%*s] %3d %%", bar,
                 "========================================", 40 - bar, "", pc);
  }
  void clear() {
    if (tty_) std::fprintf(stderr, "\r%60s\r", "");
  }

 private:
  bool tty_;
  int last_percent_ = -1;
};

}  // namespace offline_tool
}  // namespace pdr_localization
