// pdr_localize_trace: the filter over recorded step events on a map, scored at surveyed waypoints.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "pdr_driver/command_line.h"
#include "pdr_driver/output_folder.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_localization/io/csv_io.h"
#include "pdr_localization/io/map_io.h"
#include "pdr_localization/trace_evaluation.h"
#include "pdr_localization/waypoint_scoring.h"

namespace {

const char* kUsage =
    "usage: pdr_localize_trace [--map MAP.yaml|.bt] [--floor-z ZMIN,ZMAX]\n"
    "         (--steps STEPS.csv --waypoints WAYPOINTS.csv [--out POSES.csv]\n"
    "          | --dataset DIR --steps-dir DIR)\n"
    "         [--span T0,T1] [--particles N] [--seed S] [--inflation R] [--unknown-free]\n"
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
    "A waypoint more than 1 s outside the recording's time span is not scored (counted and\n"
    "named), one within 1 s of it is scored with the track held at its end (waypoint_scoring.h).\n"
    "The span: --span, with --dataset the samples of DIR/traces/<id>.imu.csv when it is there,\n"
    "else open-ended from the first waypoint (the steps say nothing of when the recording\n"
    "ended: every later waypoint is scored, the track held after its last step).\n"
    "  --span T0,T1         the recording's first and last sample [s] (one trace)\n"
    "  --floor-z ZMIN,ZMAX  an OctoMap's floor: the heights [m] it spans (default 0,2)\n"
    "  --particles N        maximum particle count (default 5000)\n"
    "  --seed S             random seed of the filter (default 1)\n"
    "  --inflation R        [m] cells within R of a wall are walls too (default 0)\n"
    "  --unknown-free       the map's unknown cells are free (default: walls)\n"
    "  --out POSES.csv      the filter's track t,x,y (with --map; its folder is created when it\n"
    "                       is not there)\n";

bool exists(const std::string& p) { return std::ifstream(p).good(); }

// One trace to run: its steps, its waypoints and, when known, its recording (the span).
struct Run {
  std::string steps, waypoints, recording;
};

// The span a trace's waypoints are scored against (waypoint_scoring.h's rule): `given`
// (--span), the recording's samples, or, with neither, from the first waypoint (where the
// filter's track starts) on without an end: a walker who stands after the last step is still
// where the track ends, and the steps do not say when the recording stopped. `from` says which.
// Throws naming the recording.
pdr_localization::TimeSpan traceSpan(const Run& r, const std::vector<double>& given,
                                     const std::vector<pdr_localization::Waypoint>& wps,
                                     std::string* from) {
  if (!given.empty()) {
    *from = "--span";
    return {given[0], given[1]};
  }
  if (!r.recording.empty()) {
    const pdr_driver::ReadResult rec = pdr_driver::readImuCsv(r.recording);
    if (!rec.ok) throw std::runtime_error(rec.error);
    if (rec.samples.empty()) throw std::runtime_error(r.recording + ": no samples");
    *from = r.recording;
    return {rec.samples.front().t, rec.samples.back().t};
  }
  *from = "the first waypoint on (no recording, no --span)";
  return {wps.front().t, std::numeric_limits<double>::infinity()};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pdr_localization;
  std::string map, steps, waypoints, out, dataset, steps_dir;
  double z_min = 0.0, z_max = 2.0, inflation = 0.0;
  std::vector<double> span;  // --span T0,T1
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
    } else if (cli.is("--span")) {
      span = cli.numbers(2);
      if (!(span[0] <= span[1])) cli.fail("--span: T0 after T1");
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
  if (!single && !span.empty())
    cli.fail("--span is one trace's (--dataset reads each trace's <id>.imu.csv)");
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
    std::vector<Run> runs;
    if (single) {
      runs.push_back({steps, waypoints, ""});
    } else {
      const std::vector<std::string> ids = io::listTraceIds(dataset + "/traces", ".waypoints.csv");
      long missing = 0;
      for (const auto& id : ids) {
        const std::string s = steps_dir + "/" + id + ".steps.csv";
        if (exists(s)) {
          const std::string rec = dataset + "/traces/" + id + ".imu.csv";
          runs.push_back({s, dataset + "/traces/" + id + ".waypoints.csv", exists(rec) ? rec : ""});
        } else {
          ++missing;
        }
      }
      std::cout << ids.size() << " traces, " << runs.size() << " with steps, " << missing
                << " without (skipped)\n";
    }
    std::vector<double> all_pf, all_dr;
    std::size_t left_out = 0, held = 0;
    for (const auto& r : runs) {
      const auto st = io::readStepCsv(r.steps);
      const auto all = io::readWaypointCsv(r.waypoints);
      if (all.size() < 2) {
        // The first waypoint is the start, the later ones are scored: nothing to run on. One
        // named trace is an input error; in a dataset the trace is left out, said so.
        if (single) throw io::MapError(r.waypoints + ": fewer than 2 waypoints (t,x,y rows)");
        std::cout << r.waypoints << ": fewer than 2 waypoints, skipped\n";
        continue;
      }
      std::string from;
      const TimeSpan ts = traceSpan(r, span, all, &from);
      const SpanSplit split = splitBySpan(all, ts);
      const std::vector<Waypoint>& wp = split.scored;
      left_out += split.before.size() + split.after.size();
      held += split.held;
      const std::string text = spanText(split, ts);
      if (!text.empty())
        std::cout << r.waypoints << ": " << text << " (the span from " << from << ")\n";
      if (wp.size() < 2) {
        // None scored: one named trace is an input error (another clock?), in a dataset the
        // trace is left out, said so.
        char none[400];
        std::snprintf(none, sizeof none,
                      "%s: no waypoint after the first lies within %.0f s of the recording's "
                      "time span [%.3f, %.3f] s (the span from %s)",
                      r.waypoints.c_str(), kSpanTolerance, ts.begin, ts.end, from.c_str());
        if (single) throw io::MapError(none);
        std::cout << none << ", skipped\n";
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
            r.steps.c_str(), st.size(), rotation * 180.0 / M_PI, f.median, f.p90, f.max, f.n);
        continue;
      }
      const TraceEvaluation ev =
          evaluateTrace(st, wp, constraint, fc, StepMotionConfig(), static_cast<uint64_t>(seed));
      all_pf.insert(all_pf.end(), ev.filter_errors.begin(), ev.filter_errors.end());
      all_dr.insert(all_dr.end(), ev.dead_reckoning_errors.begin(), ev.dead_reckoning_errors.end());
      std::printf(
          "%s: %zu steps, filter median %.2f m, dead reckoning (oracle) median %.2f m, "
          "deaths %ld, revivals %ld, injections %ld\n",
          r.steps.c_str(), st.size(), percentile(ev.filter_errors, 0.5),
          percentile(ev.dead_reckoning_errors, 0.5), ev.stats.deaths, ev.stats.revivals,
          ev.stats.global_injections);
      if (single && !out.empty()) {
        pdr_driver::createParentFolder(out);
        std::ofstream f(out);
        if (!f) throw io::MapError(out + ": cannot create file");
        f << "t,x,y\n";
        f.precision(16);  // 1 us on Unix stamps
        for (const auto& p : ev.filter_track) f << p.t << "," << p.x << "," << p.y << "\n";
        f.close();  // flushes: a full disk shows here
        if (!f) throw io::MapError(out + ": write failed");
      }
    }
    char counts[160];
    std::snprintf(counts, sizeof counts,
                  " (%zu more than %.0f s outside their recording's span not scored, %zu within "
                  "it held at its end)",
                  left_out, kSpanTolerance, held);
    if (!constraint && !all_dr.empty()) {
      std::printf(
          "all: %zu waypoints, dead reckoning (oracle heading) median %.2f m p90 %.2f m%s\n",
          all_dr.size(), percentile(all_dr, 0.5), percentile(all_dr, 0.9), counts);
    }
    if (!all_pf.empty()) {
      std::printf(
          "all: %zu waypoints, filter median %.2f m p90 %.2f m; dead reckoning (oracle "
          "heading) median %.2f m p90 %.2f m%s\n",
          all_pf.size(), percentile(all_pf, 0.5), percentile(all_pf, 0.9), percentile(all_dr, 0.5),
          percentile(all_dr, 0.9), counts);
    }
  } catch (const std::exception& e) {
    std::cerr << "pdr_localize_trace: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
