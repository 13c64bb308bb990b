#include "site1_breakdown_options.h"

#include <algorithm>
#include <cstring>

#include "pdr_driver/command_line.h"

namespace pdr_localization {
namespace site1 {

namespace {

enum class Value { None, Text, Number, Count };

struct Option {
  const char* name;
  Value value;
  const char* arg;  // the value's name in the usage ("" for a flag)
  const char* help;
  long lo = 0, hi = 0;  // a Count's range
};

// Every option the breakdown reads, in the order of its usage.
const Option kOptions[] = {
    {"--model", Value::Text, "M", "step-length model: fuzzy (default), weinberg, kim, ..."},
    {"--height", Value::Number, "H", "the walker's height [m] for the step-length model"},
    {"--method", Value::Text, "M", "step detector (pdr_fusion's step methods; default handheld)"},
    {"--init-timeout", Value::Number, "S", "attitude init_timeout [s]"},
    {"--magnetic", Value::None, "", "read the magnetometer (magnetic start, each step's field)"},
    {"--mag-gain", Value::Number, "G", "with --magnetic: heading mag_gain (default 0)"},
    {"--running-hard-iron", Value::None, "", "the pipeline's causal running hard-iron estimate"},
    {"--running-hard-iron-wait", Value::None, "",
     "the same, the field not read before the estimate is known"},
    {"--hi-forgetting", Value::Number, "S", "the running estimate's forgetting_time [s]"},
    {"--hi-excitation", Value::Number, "E", "the running estimate's min_excitation"},
    {"--hi-report", Value::None, "", "with a running estimate: when it was known per walk (RHI)"},
    {"--hard-iron", Value::None, "", "each walk's whole-walk hard-iron fit taken off its field"},
    {"--hard-iron-after", Value::Number, "S",
     "with --hard-iron: only the steps beginning S s into the walk"},
    {"--naive-heading", Value::Number, "TAU",
     "the steps' headings from the yaw about gravity low-passed over TAU s"},
    {"--k", Value::Number, "K", "the naive step counter's Weinberg constant (default 0.45)"},
    {"--quiet", Value::None, "", "no per-walk lines, only the summaries"},
    {"--mag", Value::None, "", "per walk the map yaw of the field at the start (MAG lines)"},
    {"--mag-window", Value::Number, "S",
     "with --mag: seconds after the first waypoint (default 2)"},
    {"--walk-dir", Value::None, "", "the walking direction from the acceleration, per walk"},
    {"--filter", Value::None, "",
     "the particle filter on map.yaml too (the options below need it)"},
    {"--particles", Value::Count, "N", "the filter's particles (default 5000)", 1, 10000000},
    {"--seed", Value::Count, "N", "the filter's random seed (default 1)", 0, 2147483647},
    {"--free-thresh", Value::Number, "P", "the map's free_thresh (default map.yaml's)"},
    {"--crossing-weight", Value::Number, "W", "the walls' crossing_weight"},
    {"--inflation", Value::Number, "R", "the walls' inflation_radius [m]"},
    {"--depth-sigma", Value::Number, "S", "the walls' unknown_depth_sigma [m]"},
    {"--unknown-free", Value::None, "", "unknown cells are free, not walls"},
    {"--no-map", Value::None, "", "the filter without the map's walls"},
    {"--start-sigma", Value::Number, "M", "the start position's sigma [m] (default 1)"},
    {"--oracle-start", Value::None, "", "the filter told the oracle start heading"},
    {"--loo-prior", Value::None, "", "start-heading prior from the other walks (leave-one-out)"},
    {"--prior-sigma-scale", Value::Number, "F", "with --loo-prior: its sigma times F (default 1)"},
    {"--loo-scale", Value::None, "", "each walk's step constant from the other walks' scale"},
    {"--mag-obs", Value::Number, "SIGMA", "the field observed through the walk, sigma [rad]"},
    {"--gate-norm", Value::Number, "UT", "with --mag-obs: a step's field refused beyond UT of |B|"},
    {"--gate-dip", Value::Number, "DEG", "with --mag-obs: a step's field refused beyond DEG dip"},
    {"--ess", Value::Number, "R", "the filter's resample_ess_ratio (default 0.5)"},
    {"--scale-sigma", Value::Number, "S", "the filter's initial_scale_sigma"},
    {"--absolute-variance", Value::None, "", "heading_variance_increments false"},
    {"--offset-walk", Value::Number, "S", "the motion model's offset_walk_sigma [rad/step]"},
    {"--scale-walk", Value::Number, "S", "the motion model's scale_walk_sigma [1/step]"},
    {"--heading-min", Value::Number, "S", "the motion model's heading_sigma_min [rad]"},
    {"--length-min", Value::Number, "S", "the motion model's length_sigma_min [m]"},
    {"--smooth", Value::None, "", "the genealogy smoother's errors too"},
    {"--smoothers", Value::None, "", "the candidate offline smoothers (SMOOTHER lines)"},
    {"--lags", Value::Text, "L1,L2,..", "with --smoothers: fixed lags [steps] (default 10,20,40)"},
    {"--ffbsi", Value::Count, "M", "with --smoothers: backward-simulated trajectories", 0, 100000},
    {"--no-two-pass", Value::None, "", "with --smoothers: no two-pass candidate"},
    {"--why", Value::None, "", "per walk where the filter's error comes from (WHY lines)"},
    {"--field-map", Value::Number, "CELL", "the field direction map in CELL m cells"},
    {"--norm-map", Value::Number, "CELL", "the field norm map in CELL m cells"},
    {"--track-dir", Value::Text, "DIR",
     "the filter's track per walk as DIR/<id>.track.csv (created)"},
};

const Option* find(const std::string& name) {
  const auto it = std::find_if(std::begin(kOptions), std::end(kOptions),
                               [&](const Option& o) { return name == o.name; });
  return it == std::end(kOptions) ? nullptr : it;
}

}  // namespace

std::string breakdownUsage() {
  std::string u =
      "usage: site1_breakdown DATASET_DIR [options]\n"
      "Per walk of a dataset laid out as indoor-location-site1-f1 (traces/<id>.imu.csv and\n"
      "<id>.waypoints.csv, map.yaml): our steps beside a naive step counter's, the least-squares\n"
      "scale and rotation onto the surveyed points, the oracle errors; with --filter the\n"
      "particle filter's (pdr_localization/doc/site1.md).\n"
      "Options:\n";
  for (const Option& o : kOptions) {
    std::string left = std::string("  ") + o.name + (*o.arg ? " " : "") + o.arg;
    left.resize(std::max<std::size_t>(left.size() + 1, 30), ' ');
    u += left + o.help + "\n";
  }
  return u;
}

std::string checkBreakdownArguments(int argc, const char* const* argv) {
  pdr_driver::CommandLine cli("site1_breakdown", argc, argv, breakdownUsage());
  // Each is printed as often as it is given.
  cli.repeatable({"--field-map", "--norm-map"});
  std::string site;
  while (cli.next()) {
    const Option* o = find(cli.arg());
    if (site.empty()) {
      if (cli.isOption()) cli.fail("the first argument is DATASET_DIR, not " + cli.arg());
      site = cli.arg();
    } else if (o == nullptr) {
      cli.unknown();
    } else if (o->value == Value::Text) {
      cli.value();
    } else if (o->value == Value::Number) {
      cli.number();
    } else if (o->value == Value::Count) {
      cli.integer(o->lo, o->hi);
    }
  }
  if (site.empty()) cli.fail("name the DATASET_DIR");
  return site;
}

}  // namespace site1
}  // namespace pdr_localization
