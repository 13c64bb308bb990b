// pdr_localize_trace: the filter over recorded step events on a map, scored at surveyed waypoints.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "pdr_driver/command_line.h"
#include "pdr_localization/io/csv_io.h"
#include "pdr_localization/io/map_io.h"
#include "pdr_localization/trace_evaluation.h"

namespace {

const char* kUsage =
    "usage: pdr_localize_trace [--map MAP.yaml|.bt] [--floor-z ZMIN,ZMAX]\n"
    "         (--steps STEPS.csv --waypoints WAYPOINTS.csv [--out POSES.csv]\n"
    "          | --dataset DIR --steps-dir DIR)\n"
    "         [--particles N] [--seed S] [--inflation R] [--unknown-free]\n"
    "\n"
    "Runs the particle filter over step events (CSV columns t,length,heading[,length_variance,\n"
    "heading_variance]; t in s, length in m, heading in rad ENU yaw) from the first waypoint with "
    "an\n"
    "unknown heading, and prints the position error at the later waypoints (CSV t,x,y) beside "
    "dead\n"
    "reckoning given the best start heading (oracle). With --dataset, every trace\n"
    "DIR/traces/<id>.waypoints.csv that has STEPS_DIR/<id>.steps.csv is run.\n"
    "Without --map only dead reckoning is scored (a track with no floor plan, e.g. an OxIOD\n"
    "sequence's Vicon waypoints from ./pdr import --format oxiod --waypoints-out).\n"
    "  --floor-z ZMIN,ZMAX  an OctoMap's floor: the heights [m] it spans (default 0,2)\n"
    "  --particles N        maximum particle count (default 5000)\n"
    "  --seed S             random seed of the filter (default 1)\n"
    "  --inflation R        [m] cells within R of a wall are walls too (default 0)\n"
    "  --unknown-free       the map's unknown cells are free (default: walls)\n";

bool exists(const std::string& p) { return std::ifstream(p).good(); }

}  // namespace

int main(int argc, char** argv) {
  using namespace pdr_localization;
  std::string map, steps, waypoints, out, dataset, steps_dir;
  double z_min = 0.0, z_max = 2.0, inflation = 0.0;
  long particles = 5000, seed = 1;
  bool unknown_free = false;
  pdr_driver::CommandLine cli("pdr_localize_trace", argc, argv, kUsage);
  while (cli.next()) {
    if (cli.is("--map")) {
      map = cli.value();
    } else if (cli.is("--steps")) {
      steps = cli.value();
    } else if (cli.is("--waypoints")) {
      waypoints = cli.value();
    } else if (cli.is("--out")) {
      out = cli.value();
    } else if (cli.is("--dataset")) {
      dataset = cli.value();
    } else if (cli.is("--steps-dir")) {
      steps_dir = cli.value();
    } else if (cli.is("--particles")) {
      particles = cli.integer(1, 10000000);
    } else if (cli.is("--seed")) {
      seed = cli.integer(0, 2147483647);
    } else if (cli.is("--inflation")) {
      inflation = cli.number(0.0, 100.0);
    } else if (cli.is("--unknown-free")) {
      unknown_free = true;
    } else if (cli.is("--floor-z")) {
      const std::vector<double> z = cli.numbers(2);
      z_min = z[0];
      z_max = z[1];
    } else {
      cli.unknown();
    }
  }
  const bool single = !steps.empty() || !waypoints.empty();
  if (single == !dataset.empty()) cli.fail("give either --steps and --waypoints, or --dataset");
  if (single && (steps.empty() || waypoints.empty()))
    cli.fail("--steps and --waypoints go together");
  if (!single && steps_dir.empty()) cli.fail("--dataset needs --steps-dir");
  if (map.empty() && !out.empty()) cli.fail("--out needs --map (it writes the filter's track)");
  if (!out.empty()) cli.refuseOverwriting("--out", out, {steps, waypoints, map});
  try {
    WallMapConfig walls;
    walls.inflation_radius = inflation;
    walls.unknown_is_wall = !unknown_free;
    std::shared_ptr<WallConstraint> constraint;
    if (!map.empty())
      constraint = std::make_shared<WallConstraint>(
          std::make_shared<WallMap>(io::loadAnyMap(map, z_min, z_max), walls));
    ParticleFilterConfig fc;
    fc.max_particles = static_cast<int>(particles);
    fc.min_particles = std::min<int>(fc.min_particles, fc.max_particles);
    std::vector<std::pair<std::string, std::string>> runs;  // steps, waypoints
    if (single) {
      runs.emplace_back(steps, waypoints);
    } else {
      const std::vector<std::string> ids = io::listTraceIds(dataset + "/traces", ".waypoints.csv");
      long missing = 0;
      for (const auto& id : ids) {
        const std::string s = steps_dir + "/" + id + ".steps.csv";
        if (exists(s)) {
          runs.emplace_back(s, dataset + "/traces/" + id + ".waypoints.csv");
        } else {
          ++missing;
        }
      }
      std::cout << ids.size() << " traces, " << runs.size() << " with steps, " << missing
                << " without (skipped)\n";
    }
    std::vector<double> all_pf, all_dr;
    for (const auto& r : runs) {
      const auto st = io::readStepCsv(r.first);
      const auto wp = io::readWaypointCsv(r.second);
      if (wp.size() < 2) {
        // The first waypoint is the start, the later ones are scored: nothing to run on. One
        // named trace is an input error; in a dataset the trace is left out, said so.
        if (single) throw io::MapError(r.second + ": fewer than 2 waypoints (t,x,y rows)");
        std::cout << r.second << ": fewer than 2 waypoints, skipped\n";
        continue;
      }
      if (!constraint) {  // no floor plan: dead reckoning alone, rotated as the oracle rotates it
        double rotation = 0.0;
        const std::vector<double> dr = oracleDeadReckoningErrors(st, wp, &rotation);
        all_dr.insert(all_dr.end(), dr.begin(), dr.end());
        const ErrorFigures f = errorFigures(dr);
        std::printf(
            "%s: %zu steps, dead reckoning (oracle rotation %.1f deg) median %.2f m p90 %.2f m "
            "max %.2f m over %zu waypoints\n",
            r.first.c_str(), st.size(), rotation * 180.0 / M_PI, f.median, f.p90, f.max, f.n);
        continue;
      }
      const TraceEvaluation ev =
          evaluateTrace(st, wp, constraint, fc, StepMotionConfig(), static_cast<uint64_t>(seed));
      all_pf.insert(all_pf.end(), ev.filter_errors.begin(), ev.filter_errors.end());
      all_dr.insert(all_dr.end(), ev.dead_reckoning_errors.begin(), ev.dead_reckoning_errors.end());
      std::printf(
          "%s: %zu steps, filter median %.2f m, dead reckoning (oracle) median %.2f m, "
          "deaths %ld, revivals %ld, injections %ld\n",
          r.first.c_str(), st.size(), percentile(ev.filter_errors, 0.5),
          percentile(ev.dead_reckoning_errors, 0.5), ev.stats.deaths, ev.stats.revivals,
          ev.stats.global_injections);
      if (single && !out.empty()) {
        std::ofstream f(out);
        if (!f) throw io::MapError(out + ": cannot create file");
        f << "t,x,y\n";
        f.precision(16);  // 1 us on Unix stamps
        for (const auto& p : ev.filter_track) f << p.t << "," << p.x << "," << p.y << "\n";
        f.close();  // flushes: a full disk shows here
        if (!f) throw io::MapError(out + ": write failed");
      }
    }
    if (!constraint && !all_dr.empty()) {
      std::printf("all: %zu waypoints, dead reckoning (oracle heading) median %.2f m p90 %.2f m\n",
                  all_dr.size(), percentile(all_dr, 0.5), percentile(all_dr, 0.9));
    }
    if (!all_pf.empty()) {
      std::printf(
          "all: %zu waypoints, filter median %.2f m p90 %.2f m; dead reckoning (oracle "
          "heading) median %.2f m p90 %.2f m\n",
          all_pf.size(), percentile(all_pf, 0.5), percentile(all_pf, 0.9), percentile(all_dr, 0.5),
          percentile(all_dr, 0.9));
    }
  } catch (const std::exception& e) {
    std::cerr << "pdr_localize_trace: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
