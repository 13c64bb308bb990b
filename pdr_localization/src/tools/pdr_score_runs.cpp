// pdr_score_runs (./pdr score-runs): the errors of several pdr_offline runs at their surveyed
// points (each run's errors.csv) pooled, per estimate: walks, points, median / p90 / max over
// the pooled points and the median of the walks' medians (run_pooling.h).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "pdr_driver/command_line.h"
#include "pdr_localization/io/csv_io.h"
#include "pdr_localization/run_pooling.h"
#include "pdr_localization/waypoint_scoring.h"

namespace {

namespace fs = std::filesystem;
using namespace pdr_localization;

const char* kUsage =
    "usage: pdr_score_runs RUN_DIR...\n"
    "Pools the errors at surveyed points of ./pdr offline runs (their errors.csv). A RUN_DIR is\n"
    "a ./pdr offline --out folder holding errors.csv, or a folder whose every subfolder is one\n"
    "(one per walk; a subfolder without errors.csv is an error). Prints, per estimate the runs\n"
    "have (the estimate of poses.csv, the smoothed track of --smooth, the oracle's dead\n"
    "reckoning), the walks, the points, the median, 90th percentile and maximum [m] over the\n"
    "pooled points and the median of the walks' medians; the points not scored (more than 1 s\n"
    "outside their recording's time span: errors.csv's scored 0) are counted and their runs\n"
    "named.\n"
    "Exit status: 0 done, 1 input error (the file, line and column named), 2 bad arguments.\n";

// What the output calls an estimate (errors.csv's column).
std::string label(const std::string& column) {
  if (column == "error") return "estimate (poses.csv)";
  if (column == "smoothed_error") return "smoothed (smoothed.csv)";
  if (column == "oracle_error") return "oracle dead reckoning";
  return column;
}

// The run folders of the arguments, in order (a parent's subfolders sorted). Throws
// std::runtime_error naming a folder that is not there, one without errors.csv, or one given
// twice.
std::vector<std::string> runFolders(const std::vector<std::string>& args) {
  std::vector<std::string> runs;
  for (const std::string& a : args) {
    std::error_code ec;
    if (!fs::is_directory(a, ec))
      throw std::runtime_error(a + (fs::exists(a, ec) ? ": not a folder" : ": no such folder"));
    if (fs::exists(fs::path(a) / "errors.csv", ec)) {
      runs.push_back(a);
      continue;
    }
    std::vector<std::string> subs;
    for (fs::directory_iterator it(a, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_directory(ec)) subs.push_back(it->path().string());
    if (ec) throw std::runtime_error(a + ": cannot read the folder (" + ec.message() + ")");
    if (subs.empty())
      throw std::runtime_error(a + ": no errors.csv in it and no run folders under it");
    std::sort(subs.begin(), subs.end());
    for (const std::string& s : subs) {
      if (!fs::exists(fs::path(s) / "errors.csv", ec))
        throw std::runtime_error(s + ": no errors.csv (a ./pdr offline --out folder of a run " +
                                 "with surveyed waypoints?)");
      runs.push_back(s);
    }
  }
  std::map<std::string, std::string> seen;  // canonical path -> as given
  for (const std::string& r : runs) {
    const std::string c = fs::weakly_canonical(r).string();
    const auto it = seen.emplace(c, r);
    if (!it.second)
      throw std::runtime_error(r + ": the same run as " + it.first->second +
                               " (given twice: its points would count twice)");
  }
  return runs;
}

}  // namespace

int main(int argc, char** argv) {
  pdr_driver::CommandLine cli("pdr_score_runs", argc, argv, kUsage);
  std::vector<std::string> args;
  while (cli.next()) {
    if (cli.isOption()) cli.unknown();
    args.push_back(cli.arg());
  }
  if (args.empty()) cli.fail("give one or more RUN_DIR");
  try {
    std::vector<WalkErrors> walks;
    std::size_t points = 0, not_scored = 0;
    std::string left_out, empty;
    for (const std::string& dir : runFolders(args)) {
      walks.push_back(io::readErrorsCsv((fs::path(dir) / "errors.csv").string()));
      WalkErrors& w = walks.back();
      w.name = dir;
      points += w.points;
      not_scored += w.not_scored;
      if (w.not_scored > 0) left_out += " " + dir + " (" + std::to_string(w.not_scored) + ")";
      if (w.points == w.not_scored) empty += " " + dir;
    }
    std::printf("%zu %s, %zu surveyed points after their starts, %zu not scored", walks.size(),
                walks.size() == 1 ? "walk" : "walks", points, not_scored);
    if (not_scored > 0)
      std::printf(" (more than %.0f s outside their recording's time span):%s", kSpanTolerance,
                  left_out.c_str());
    std::printf("\n");
    if (!empty.empty()) std::printf("walks without a scored point:%s\n", empty.c_str());
    const std::vector<PooledEstimate> pooled = poolWalks(walks);
    bool any = false;
    for (const PooledEstimate& p : pooled) {
      if (p.walks == 0) continue;
      any = true;
      std::printf(
          "%s: %zu %s, %zu points: median %.2f m, p90 %.2f m, max %.2f m; median of the "
          "walks' medians %.2f m\n",
          label(p.name).c_str(), p.walks, p.walks == 1 ? "walk" : "walks", p.pooled.n,
          p.pooled.median, p.pooled.p90, p.pooled.max, p.median_of_medians);
    }
    if (!any) throw std::runtime_error("no scored point in any of the runs");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pdr_score_runs: %s\n", e.what());
    return 1;
  }
  return 0;
}
