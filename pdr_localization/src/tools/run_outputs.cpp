#include "run_outputs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "pdr_localization/io/map_io.h"
#include "pdr_localization/io/trajectory_plot.h"

namespace pdr_localization {
namespace offline_tool {

void writeTrajectoryPng(const std::string& path, const OccupancyGrid* map,
                        const std::vector<Eigen::Vector2d>& estimate_path,
                        const std::vector<Eigen::Vector2d>& dr_path,
                        const std::vector<std::vector<Eigen::Vector2d>>& snapshots,
                        const std::vector<Eigen::Vector2d>& smoothed_path, const RunScore* score) {
  std::vector<Eigen::Vector2d> waypoints;
  std::vector<std::vector<Eigen::Vector2d>> misses;  // waypoint -> estimate at its time
  if (score) {
    waypoints.emplace_back(score->start.x, score->start.y);
    for (const ScoredWaypoint& w : score->later) {
      const Eigen::Vector2d p(w.waypoint.x, w.waypoint.y);
      waypoints.push_back(p);
      if (w.scored) misses.push_back({p, w.estimate});
    }
  }
  const std::vector<Eigen::Vector2d>& surveyed = waypoints;
  OccupancyGrid grid;
  if (map) {
    // The map around what is drawn: a walk over a large plan is not a speck in the image.
    std::vector<Eigen::Vector2d> drawn = estimate_path;
    for (const auto* part : {&dr_path, &smoothed_path, &surveyed})
      drawn.insert(drawn.end(), part->begin(), part->end());
    for (const auto& snapshot : snapshots)
      drawn.insert(drawn.end(), snapshot.begin(), snapshot.end());
    grid = io::plotWindow(*map, drawn, io::kPlotMargin);
  } else {
    Eigen::Vector2d lo = estimate_path.empty() ? Eigen::Vector2d::Zero() : estimate_path[0];
    Eigen::Vector2d hi = lo;
    for (const auto* part : {&estimate_path, &surveyed}) {
      for (const auto& p : *part) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    }
    GridInfo info;
    info.resolution = std::max(0.05, (hi - lo).maxCoeff() / 1500.0);
    info.origin_x = lo.x() - 2.0;
    info.origin_y = lo.y() - 2.0;
    info.width = static_cast<int>((hi.x() - lo.x() + 4.0) / info.resolution) + 1;
    info.height = static_cast<int>((hi.y() - lo.y() + 4.0) / info.resolution) + 1;
    grid = OccupancyGrid(info, OccupancyGrid::kFree);
  }
  const int scale = std::max(1, std::min(8, 1200 / std::max(grid.width(), grid.height())));
  io::TrajectoryPlot plot(grid, scale);
  const io::Rgb shades[4] = {{255, 200, 120}, {255, 160, 60}, {230, 110, 0}, {170, 60, 0}};
  for (std::size_t k = 0; k < snapshots.size(); ++k)
    plot.drawPoints(snapshots[k], shades[std::min<std::size_t>(k, 3)], 1);
  plot.drawPath(dr_path, {120, 120, 255}, 2);
  plot.drawPath(estimate_path, {220, 20, 60}, 3);
  plot.drawPath(smoothed_path, {150, 0, 210}, 2);
  for (const auto& miss : misses) plot.drawPath(miss, {40, 40, 40}, 1);
  plot.drawPoints(waypoints, {0, 150, 150}, 4);
  if (!waypoints.empty()) plot.drawMarker(waypoints.front(), {0, 150, 150}, 9);
  if (!estimate_path.empty()) {
    plot.drawMarker(estimate_path.front(), {0, 120, 0}, 8);
    plot.drawMarker(estimate_path.back(), {220, 20, 60}, 8);
  }
  io::writePng(path, plot.image());
}

void printSummary(const offline::OfflineRunner& runner, std::size_t n, const std::string& out_dir) {
  const auto& c = runner.attitudeStage().counters();
  const auto& oc = runner.counters();
  const auto& p = runner.pose();
  std::fprintf(stderr,
               "pdr_offline: %zu samples, %llu steps (%llu without a length, dropped), %llu "
               "non-finite skipped, %llu gaps, %llu backward jumps; %s (%.2f, %.2f) -> %s\n",
               n, static_cast<unsigned long long>(oc.steps),
               static_cast<unsigned long long>(oc.steps_without_length),
               static_cast<unsigned long long>(c.non_finite),
               static_cast<unsigned long long>(c.gaps),
               static_cast<unsigned long long>(c.time_backwards),
               runner.hasFilter() ? "filter" : "dead reckoning", p.x, p.y, out_dir.c_str());
  if (runner.filter()) {
    const auto& fs = runner.filter()->stats();
    std::fprintf(stderr,
                 "pdr_offline: filter: %ld resamples, %ld deaths, %ld revivals, %ld global "
                 "injections\n",
                 fs.resamples, fs.deaths, fs.revivals, fs.global_injections);
    if (runner.config().filter.keep_lineage)
      std::fprintf(stderr,
                   "pdr_offline: --smooth: %zu smoothed poses; lineage held %.1f MB at most "
                   "(%.1f MB at the end)\n",
                   runner.smoothedPoses().size(), runner.filter()->lineagePeakBytes() / 1e6,
                   runner.filter()->lineageBytes() / 1e6);
    if (runner.config().filter.mag_observation) {
      std::size_t with_field = 0;
      for (const auto& s : runner.steps()) with_field += std::isfinite(s.field_yaw) ? 1 : 0;
      std::fprintf(stderr, "pdr_offline: %s%zu of %zu steps carried the field direction\n",
                   with_field == 0 ? "warning: --mag-observation: " : "", with_field,
                   runner.steps().size());
    }
  }
  if (const FloorTracker* ft = runner.floorTracker()) {
    const FloorTrackerCounters& f = ft->counters();
    const ClimbCounters& cl = runner.climbDetector()->counters();
    std::fprintf(
        stderr,
        "pdr_offline: --barometer: %llu pressures (%llu rejected, %llu times stamped "
        "back), %llu floor changes; %llu steps climbing (their length's sigma widened), "
        "%llu without pressures enough to tell\n",
        static_cast<unsigned long long>(f.samples), static_cast<unsigned long long>(f.rejected),
        static_cast<unsigned long long>(f.time_resets), static_cast<unsigned long long>(f.changes),
        static_cast<unsigned long long>(cl.climbing_steps),
        static_cast<unsigned long long>(cl.steps_no_rate));
  }
  const std::string axis_warning = runner.attitudeStage().forwardAxisWarning();
  if (!axis_warning.empty()) {
    std::fprintf(stderr,
                 "pdr_offline: warning: the %s: is the sensor mounted as configured? "
                 "(--forward-axis auto uses the estimate)\n",
                 axis_warning.c_str());
  }
  if (runner.attitudeStage().forwardAxisDegenerate()) {
    std::fprintf(stderr,
                 "pdr_offline: warning: the forward axis was vertical at start; the walking "
                 "heading is unusable (set --forward-axis)\n");
  }
}

void removeStaleOutput(const std::string& dir, const char* file) {
  std::error_code ec;
  const std::string path = dir + "/" + file;
  if (!std::filesystem::exists(path, ec)) return;
  if (!std::filesystem::remove(path, ec))
    throw std::runtime_error(path + " of an earlier run cannot be removed (" + ec.message() + ")");
  std::fprintf(stderr, "pdr_offline: removed %s of an earlier run (this run writes none)\n",
               path.c_str());
}

void removeStaleOutputs(const Options& o) {
  if (!o.write_bag) removeStaleOutput(o.out_dir, "result.bag");
  if (!o.smooth) removeStaleOutput(o.out_dir, "smoothed.csv");
}

}  // namespace offline_tool
}  // namespace pdr_localization
