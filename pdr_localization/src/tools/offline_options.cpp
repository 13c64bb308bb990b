#include "offline_options.h"

#include <ros/package.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "pdr_driver/recording_formats.h"
#include "pdr_fusion/building/building_params.h"
#include "pdr_fusion/calibration/calibration_io.h"
#include "pdr_fusion/calibration/mag_offset_file.h"
#include "pdr_fusion/config_error.h"
#include "pdr_localization/io/building_yaml.h"
#include "pdr_localization/io/map_io.h"
#include "pdr_localization/offline/survey_pipeline.h"

namespace pdr_localization {
namespace offline_tool {
namespace {

const char* kUsage =
    "usage: pdr_offline --input REC [--format FORMAT] --out DIR [options]\n"
    "  --input REC            the recording: a ROS bag (sensor_msgs/Imu on imu/data_raw) or a\n"
    "                         file (or phone app's unzipped folder) in one of the formats\n"
    "                         below, all as ./pdr import reads them\n"
    "  --format bag|%FORMATS%\n"
    "                         (default: a Sensor Logger or phyphox export or a GetSensorData\n"
    "                         logfile recognised from its header, else from the file\n"
    "                         extension, .bag or .csv); besides bag:\n"
    "%FORMAT_LIST%"
    "  CSV options (csv), as ./pdr import:\n"
    "%CSV%"
    "  format options, as ./pdr import:\n"
    "%FORMAT_OPTIONS%"
    "  --time-offset S        [s] added to every stamp of a recording file (not a bag), as\n"
    "                         ./pdr import adds it (default 0: the outputs keep the file's own\n"
    "                         time; import's default for formats whose time starts at 0 is 1)\n"
    "  --out DIR              output folder (created): steps.csv, poses.csv, result.bag,\n"
    "                         trajectory.png; with surveyed waypoints also waypoints.csv\n"
    "                         (t,x,y) and errors.csv (the estimate's error at each one)\n"
    "  --waypoints FILE       surveyed positions to score the run at (CSV t,x,y: t in the\n"
    "                         input's time base, as steps.csv's; x y [m] in the map frame),\n"
    "                         e.g. ./pdr import's --waypoints-out beside the bag it wrote.\n"
    "                         Without it the recording's own are read: indoor-location's\n"
    "                         TYPE_WAYPOINT, ipin-log's POSI (east, north of the first),\n"
    "                         oxiod's Vicon track (viN.csv beside imuN.csv, one a second),\n"
    "                         and <id>.waypoints.csv beside a csv input <id>.imu.csv. The\n"
    "                         first is the start; the later ones in the recording's time span\n"
    "                         are scored: median, p90, max of the estimate's error at their\n"
    "                         times, beside dead reckoning with the oracle rotation (the best\n"
    "                         constant rotation about the first, which knows the waypoints)\n"
    "  --no-waypoints         do not read the recording's waypoints (nor score the run)\n"
    "  --placement waist|handheld   (default waist: forward = body +x, forward-velocity steps;\n"
    "                         handheld: +y, vertical-acceleration steps, 1 s attitude start)\n"
    "  --forward-axis X,Y,Z|auto   body axis whose horizontal projection is forward (overrides\n"
    "                         it); auto: estimated from the walk in a first pass over the input\n"
    "                         (exits 1 when the walk does not determine it)\n"
    "  --method forward_velocity|vertical_acceleration|combined   step detector\n"
    "  --calibration FILE     pdr_calibrate's YAML (accelerometer: / gyroscope: sections)\n"
    "  --magnetometer         magnetometer aiding (off by default, as the attitude node)\n"
    "  --mag-initial-yaw      (with --magnetometer) the start heading from the field: the\n"
    "                         steps' headings are magnetic (attitude ~heading/mag_initial_yaw)\n"
    "  --mag-gain G           (with --magnetometer) pull towards the magnetic heading [1/s],\n"
    "                         [0, 10] (default 0.05; 0 = none)\n"
    "  --mag-hard-iron none|walk|running   the magnetometer's hard-iron offset (a phone's own\n"
    "                         field) taken from the field readings. walk: fitted over the whole\n"
    "                         recording in a first pass, at the attitude's orientations (offline\n"
    "                         only; fewer than 100 oriented samples with a field: read as\n"
    "                         recorded, and said; none: exit 1); running: the pipeline's causal\n"
    "                         running estimate (attitude ~heading/mag_hard_iron running, as the\n"
    "                         nodes). Needs the field used (--magnetometer or --mag-observation).\n"
    "                         Default none: the readings as recorded\n"
    "  --mag-offset X,Y,Z     [uT] a hard-iron offset known beforehand (device frame: the\n"
    "                         phone's, as --mag-hard-iron walk printed it for an earlier walk)\n"
    "                         taken from every reading, in place of the walk's own fit (the\n"
    "                         first pass only for --mag-offset-out's store; with a --building\n"
    "                         fitted with --mag-hard-iron walk);\n"
    "                         with --mag-hard-iron running the running estimate's start\n"
    "                         (attitude ~heading/mag_offset, in tesla)\n"
    "  --mag-offset-file F    the same from a file (tesla; as --mag-offset-out writes it)\n"
    "  --mag-offset-out F     a store of the phone's offset for the next run: this run's own\n"
    "                         (the walk's fit, also when --mag-offset gives the run its\n"
    "                         offset; or the running estimate at the end) added to F's runs,\n"
    "                         their median written as the fusion nodes' parameter\n"
    "                         heading/mag_offset (launch mag_offset_file:=F or\n"
    "                         mag_offset_store:=F); the causal loop: --mag-offset-file F\n"
    "                         --mag-offset-out F\n"
    "  --mag-offset-keep K    the runs F keeps, the last K (default 3, 1-100)\n"
    "  --mag-prior-time S     [s] with --mag-hard-iron running and --mag-offset: the offset's\n"
    "                         weight, as S seconds of samples (default 60; attitude\n"
    "                         ~heading/mag_hard_iron_prior_time)\n"
    "  --imu-topic T, --mag-topic T   bag topics (default imu/data_raw, imu/mag)\n"
    "  --pressure-topic T     (--barometer) the bag's sensor_msgs/FluidPressure topic (default\n"
    "                         imu/pressure)\n"
    "  --step-model fuzzy|weinberg|kim|constant|height   (default fuzzy; handheld: height)\n"
    "  --step-length BASE     fuzzy rule base (.yaml or .fll; default pdr_fuzzy's default_adult)\n"
    "  --walker-height M      walker height [0.5, 2.5] m scaling the model (default: not given)\n"
    "  --step-constant C      the step model's constant: Kim's or Weinberg's K, the constant\n"
    "                         length [m] (default the model's; height: give --walker-height)\n"
    "  --building FILE        pdr_fit_building's building.yaml: its placement, step method,\n"
    "                         step model and constant, the magnetic start heading\n"
    "                         (--magnetometer --mag-initial-yaw --mag-gain 0) and, with --map,\n"
    "                         its --heading-prior and --mag-observation; an explicit option\n"
    "                         that says otherwise is refused\n"
    "  --map MAP              map_server YAML or OctoMap .bt/.ot: runs the particle filter\n"
    "  --floor N              floor of an OctoMap (default 0)\n"
    "  --floor-bounds Z0,Z1,...   floor heights [m] of an OctoMap (default 0,2)\n"
    "  --barometer            (OctoMap --map) floors from the static pressure (a bag's\n"
    "                         sensor_msgs/FluidPressure on --pressure-topic, default\n"
    "                         imu/pressure; a CSV's p column or --pressure-file), as launch's\n"
    "                         barometer:=true: floor_tracker's core\n"
    "                         with its defaults (start floor --floor), and on a change the\n"
    "                         filter goes over to the new floor's slice as particle_filter does;\n"
    "                         poses.csv's floor column and result.bag's floor topic follow\n"
    "  --map-switch redraw|keep   what a new floor does to the filter (particle_filter\n"
    "                         ~map_switch; default redraw: a Gaussian around the estimate;\n"
    "                         keep: the same particles, scales included, on the new walls)\n"
    "  --climb-length-sigma R   (--barometer) a step taken while the altitude climbs or falls\n"
    "                         faster than 0.1 m/s (stairs) gets R times its length added to\n"
    "                         its length's sigma and is taken without the particles' step\n"
    "                         scale (particle_filter ~climb_length_sigma; default 1: the\n"
    "                         level-walking length model says little on stairs; 0: off)\n"
    "  --flatten-alpha        composite the map image's transparent pixels over white first\n"
    "                         (map_server reads them by their colour, often black: walls)\n"
    "  --initial-pose X,Y[,YAW]   start [m, m, rad] in the map frame; without YAW the start\n"
    "                         heading is unknown; without the option the filter starts\n"
    "                         uniformly over free space (dead reckoning starts at 0,0,0)\n"
    "  --start-at-waypoint    --initial-pose X,Y from the run's first surveyed point (its\n"
    "                         --waypoints, the recording's own or <id>.waypoints.csv beside\n"
    "                         it; the start heading unknown); exit 1 when it has none\n"
    "  --initial-cov XX,YY[,AA]   (with --map and a start position) the start's variances [m^2,\n"
    "                         m^2, rad^2; AA needs a YAW] (particle_filter ~initial_cov_xx,\n"
    "                         _yy, _aa; default amcl's 0.25,0.25,0.07). The start stands for\n"
    "                         where the walker is at the filter's first step: walking before\n"
    "                         it that the pipeline does not see (its attitude start) widens it\n"
    "  --particles N          maximum particle count (default 5000; minimum min(500, N))\n"
    "  --seed S               random seed of the filter (default 0)\n"
    "  --heading-prior MEAN,SIGMA   [rad] offsets drawn N(MEAN, SIGMA^2) where the heading is\n"
    "                         unknown (particle_filter ~heading_offset_prior, _mean, _sigma):\n"
    "                         the map's rotation from a magnetic heading (--mag-initial-yaw)\n"
    "  --mag-observation NORTH,SIGMA   [rad] the field over each step observes the heading\n"
    "                         offset: NORTH the map yaw of the horizontal field (a building\n"
    "                         constant), SIGMA per step (particle_filter ~mag_observation,\n"
    "                         ~mag_north_yaw, ~mag_sigma); needs a magnetometer in the input\n"
    "  --wall-crossing-weight W   [0, 1) weight factor of a step through a wall (default 0:\n"
    "                         walls are impassable; particle_filter ~wall_crossing_weight)\n"
    "  --unknown-depth-sigma S   [m] > 0: the map's unknown cells are soft walls, a step into\n"
    "                         them weighted exp(-d^2 / 2 S^2) by its depth d (particle_filter\n"
    "                         ~unknown_depth_sigma; default 0: unknown cells are walls)\n"
    "  --smooth               (with --map) also the filter's track smoothed over the whole\n"
    "                         input, from the particles' lines of ancestors (what the walk\n"
    "                         told later corrects where the walker was earlier; offline only):\n"
    "                         smoothed.csv (t,x,y,yaw,floor, the rows of poses.csv), the violet\n"
    "                         line in trajectory.png, pdr/smoothed_path in result.bag. With\n"
    "                         --barometer the track goes on through a floor change\n"
    "                         (--map-switch keep) or, after a redraw, the part before is\n"
    "                         smoothed on its own up to the switch. Memory: at\n"
    "                         most 16 bytes per particle per step (5000 particles over a 1 h\n"
    "                         walk of 6300 steps: 500 MB); lines that die at resampling are\n"
    "                         dropped, so far less is held (23 MB at most on that walk);\n"
    "                         the run's summary prints what it held\n"
    "  --no-bag               do not write result.bag\n"
    "Exit status: 0 done, 1 input error, 2 bad arguments.\n";

// The source tree's default base when it is there (a build tree: no ROS environment needed, so
// no rospack error when the tool runs without one), else the installed package's.
std::string defaultRuleBase() {
  if (std::filesystem::exists(PDR_FUZZY_DEFAULT_BASE)) return PDR_FUZZY_DEFAULT_BASE;
  const std::string pkg = ros::package::getPath("pdr_fuzzy");
  if (pkg.empty())
    throw std::runtime_error(std::string("the default rule base is neither at ") +
                             PDR_FUZZY_DEFAULT_BASE +
                             " nor in a package pdr_fuzzy on ROS_PACKAGE_PATH: give --step-length");
  return pkg + "/config/default_adult.yaml";
}

// One number of the current option's comma-separated value outside its range, worded as
// CommandLine words a whole value ("--walker-height: '7' is outside [0.5, 2.5]"):
// "--heading-prior: mean 4 is outside [-pi, pi] rad".
[[noreturn]] void failOutside(const pdr_driver::CommandLine& cli, const std::string& part,
                              double value, const std::string& range) {
  std::ostringstream v;
  v << value;
  cli.fail(cli.arg() + ": " + part + " " + v.str() + " is outside " + range);
}

// --building FILE onto the options: exits 1 when the file is bad, 2 naming both when an explicit
// option says otherwise.
void applyBuilding(Options* o, pdr_driver::CommandLine& cli) {
  io::BuildingFile b;
  try {
    b = io::readBuildingYaml(o->building);
  } catch (const io::BuildingFileError& e) {
    std::fprintf(stderr, "pdr_offline: --building: %s\n", e.what());
    std::exit(1);
  }
  const std::string file = "--building " + o->building;
  auto conflict = [&](const std::string& option, const std::string& field) {
    cli.fail(option + " conflicts with " + file + " (its " + field + ")");
  };
  if (o->placement_given && o->placement != b.placement)
    conflict("--placement " + o->placement, "placement: " + b.placement);
  if (!o->method.empty() && o->method != b.step_method)
    conflict("--method " + o->method, "step_method: " + b.step_method);
  if (!o->step_model.empty() && o->step_model != b.step_model)
    conflict("--step-model " + o->step_model, "step_model: " + b.step_model);
  if (o->step_constant > 0.0) conflict("--step-constant", "step_constant");
  if (o->height > 0.0) conflict("--walker-height", "step_constant, fitted for its walkers");
  if (o->mag_gain > 0.0) conflict("--mag-gain", "constants are fitted with --mag-gain 0");
  if (!o->heading_prior.empty()) conflict("--heading-prior", "heading_offset_mean and _sigma");
  if (!o->mag_observation.empty() && b.has_field)
    conflict("--mag-observation", "mag_north_yaw and mag_sigma");
  // A file fitted walk (its walks' field read with their own offsets removed) and the running
  // estimate started from an offset known beforehand read the field alike: accepted (the nodes
  // do the same, pdr_fusion's param_loader).
  const bool reconciled =
      o->mag_hard_iron == "running" && b.mag_hard_iron == "walk" && !o->mag_offset.empty();
  if (!o->mag_hard_iron.empty() && o->mag_hard_iron != b.mag_hard_iron && !reconciled)
    conflict("--mag-hard-iron " + o->mag_hard_iron,
             "mag_hard_iron: " + b.mag_hard_iron + ", how its walks' field was read" +
                 (o->mag_hard_iron == "running" && b.mag_hard_iron == "walk"
                      ? "; with a known start, --mag-offset or --mag-offset-file, it is taken"
                      : ""));
  // The file's settings as the nodes take them (pdr_fusion/building/building_params.h), onto the
  // options that set the same.
  const bool filter = !o->map_path.empty();
  for (const pdr_fusion::building::BuildingParam& p : pdr_fusion::building::buildingParams(b)) {
    const std::string& n = p.name;
    if (n == "placement") {
      o->placement = p.text;
    } else if (n == "steps/method") {
      o->method = p.text;
    } else if (n == "heading/use_magnetometer") {
      o->use_mag = p.flag;
    } else if (n == "heading/mag_initial_yaw") {
      o->mag_initial_yaw = p.flag;
    } else if (n == "heading/mag_gain") {
      o->mag_gain = p.number;
    } else if (n == "heading/mag_hard_iron") {
      if (!reconciled) o->mag_hard_iron = p.text;
    } else if (n == "model") {
      o->step_model = p.text;
    } else if (n == "kim_k" || n == "weinberg_k" || n == "constant_length") {
      o->step_constant = p.number;
    } else if (n == "walker_height") {
      o->height = p.number;
    } else if (n == "heading_offset_prior" || n == "mag_observation") {
      // the two numbers after each say it
    } else if (n == "heading_offset_mean" || n == "heading_offset_sigma") {
      if (filter) o->heading_prior.push_back(p.number);
    } else if (n == "mag_north_yaw" || n == "mag_sigma") {
      if (filter) o->mag_observation.push_back(p.number);
    } else {
      throw std::logic_error("pdr_offline: building parameter " + n + " has no option");
    }
  }
  if (!filter)
    std::fprintf(stderr,
                 "pdr_offline: --building without --map: its step length and magnetic start "
                 "heading apply, its heading prior and field (the filter's) do not\n");
}

void fill(std::string& text, const std::string& key, const std::string& value) {
  text.replace(text.find(key), key.size(), value);
}

}  // namespace

std::string offlineUsage() {
  std::string formats;  // "    NAME  description" lines, the names aligned
  for (const pdr_driver::RecordingFormat& f : pdr_driver::recordingFormats())
    formats += "    " + (f.name + std::string(17, ' ')).substr(0, 17) + f.description + "\n";
  std::string usage = kUsage;
  fill(usage, "%FORMATS%", pdr_driver::recordingFormatNames("|"));
  fill(usage, "%FORMAT_LIST%", formats);
  fill(usage, "%CSV%", pdr_driver::kCsvOptionsHelp);
  fill(usage, "%FORMAT_OPTIONS%", pdr_driver::kRecordingOptionsHelp);
  return usage;
}

Options parseOptions(pdr_driver::CommandLine& cli) {
  Options o;
  while (cli.next()) {
    if (cli.is("--input")) {
      o.input = cli.value();
    } else if (cli.is("--format")) {
      o.format = cli.value();
    } else if (cli.is("--out")) {
      o.out_dir = cli.value();
    } else if (o.reading.take(cli)) {
      continue;  // a format's option, checked against the format below
    } else if (cli.is("--placement")) {
      o.placement = cli.value();
      o.placement_given = true;
    } else if (cli.is("--calibration")) {
      o.calibration = cli.value();
    } else if (cli.is("--walker-height")) {
      o.height = cli.number(0.5, 2.5);
    } else if (cli.is("--method")) {
      o.method = cli.value();
    } else if (cli.is("--imu-topic")) {
      o.imu_topic = cli.value();
    } else if (cli.is("--mag-topic")) {
      o.mag_topic = cli.value();
    } else if (cli.is("--pressure-topic")) {
      o.pressure_topic = cli.value();
    } else if (cli.is("--barometer")) {
      o.barometer = true;
    } else if (cli.is("--climb-length-sigma")) {
      o.climb_length_sigma = cli.number(0.0, 10.0);
    } else if (cli.is("--map-switch")) {
      o.map_switch = cli.value();
      MapSwitchMode mode;
      if (!parseMapSwitchMode(o.map_switch, &mode))
        cli.fail("--map-switch '" + o.map_switch + "' is not redraw or keep");
    } else if (cli.is("--magnetometer")) {
      o.use_mag = true;
    } else if (cli.is("--mag-initial-yaw")) {
      o.mag_initial_yaw = true;
    } else if (cli.is("--mag-gain")) {
      o.mag_gain = cli.number(0.0, 10.0);
    } else if (cli.is("--wall-crossing-weight")) {
      const std::string text = cli.value();
      o.wall_crossing = cli.toNumber(text, "--wall-crossing-weight");
      if (!(o.wall_crossing >= 0.0 && o.wall_crossing < 1.0))
        cli.fail("--wall-crossing-weight: '" + text + "' is outside [0, 1) (1 would be no walls)");
    } else if (cli.is("--unknown-depth-sigma")) {
      o.unknown_depth_sigma = cli.number(0.0, 1e3);
    } else if (cli.is("--heading-prior")) {
      o.heading_prior = cli.numbers(2);
      if (o.heading_prior[0] < -M_PI || o.heading_prior[0] > M_PI)
        failOutside(cli, "mean", o.heading_prior[0], "[-pi, pi] rad");
      if (!(o.heading_prior[1] > 0.0 && o.heading_prior[1] <= M_PI))
        failOutside(cli, "sigma", o.heading_prior[1], "(0, pi] rad");
    } else if (cli.is("--mag-hard-iron")) {
      o.mag_hard_iron = cli.value();
      if (!pdr_fusion::building::isMagHardIronMode(o.mag_hard_iron))
        cli.fail("--mag-hard-iron '" + o.mag_hard_iron + "' is not " +
                 pdr_fusion::building::kMagHardIronModes);
    } else if (cli.is("--mag-offset")) {
      if (!o.mag_offset_file.empty()) cli.fail("--mag-offset and --mag-offset-file: give one");
      o.mag_offset = cli.numbers(3);
    } else if (cli.is("--mag-offset-file")) {
      if (!o.mag_offset.empty()) cli.fail("--mag-offset and --mag-offset-file: give one");
      o.mag_offset_file = cli.value();
      try {
        const Eigen::Vector3d t =
            pdr_fusion::calibration::readMagOffsetFile(o.mag_offset_file).offset;
        o.mag_offset = {t.x() * 1e6, t.y() * 1e6, t.z() * 1e6};  // as --mag-offset, in uT
      } catch (const std::runtime_error& e) {
        cli.fail(std::string("--mag-offset-file: ") + e.what());
      }
    } else if (cli.is("--mag-offset-out")) {
      o.mag_offset_out = cli.value();
    } else if (cli.is("--mag-offset-keep")) {
      o.mag_offset_keep = static_cast<std::size_t>(cli.integer(1, 100));
    } else if (cli.is("--mag-prior-time")) {
      o.mag_prior_time = cli.number(0.0, 1e6);
    } else if (cli.is("--mag-observation")) {
      o.mag_observation = cli.numbers(2);
      if (o.mag_observation[0] < -M_PI || o.mag_observation[0] > M_PI)
        failOutside(cli, "north yaw", o.mag_observation[0], "[-pi, pi] rad");
      if (!(o.mag_observation[1] > 0.0))
        failOutside(cli, "sigma", o.mag_observation[1], "(0, inf) rad");
    } else if (cli.is("--forward-axis")) {
      const std::string text = cli.value();
      if (text == "auto") {
        o.forward_auto = true;
        continue;
      }
      std::vector<double> v;
      for (std::size_t begin = 0;;) {
        const std::size_t comma = text.find(',', begin);
        v.push_back(cli.toNumber(text.substr(begin, comma - begin), "--forward-axis"));
        if (comma == std::string::npos) break;
        begin = comma + 1;
      }
      if (v.size() != 3)
        cli.fail("--forward-axis: expected 3 comma-separated numbers or auto, got '" + text + "'");
      o.forward = Eigen::Vector3d(v[0], v[1], v[2]);
      o.forward_auto = false;
      // A zero axis is the pipeline's "from the placement": given, it would be dropped silently.
      if (o.forward.isZero(0.0)) cli.fail("--forward-axis 0,0,0 has no direction");
    } else if (cli.is("--step-model")) {
      o.step_model = cli.value();
    } else if (cli.is("--step-constant")) {
      o.step_constant = cli.number(0.01, 10.0);
    } else if (cli.is("--building")) {
      o.building = cli.value();
    } else if (cli.is("--step-length")) {
      o.rule_base = cli.value();
    } else if (cli.is("--map")) {
      o.map_path = cli.value();
    } else if (cli.is("--floor")) {
      o.floor = cli.integer(0, 1000);
    } else if (cli.is("--floor-bounds")) {
      o.floor_bounds = cli.numbers(2, pdr_driver::CommandLine::kNoLimit);
    } else if (cli.is("--flatten-alpha")) {
      o.flatten_alpha = true;
    } else if (cli.is("--initial-pose")) {
      o.initial = cli.numbers(2, 3);
    } else if (cli.is("--start-at-waypoint")) {
      o.start_at_waypoint = true;
    } else if (cli.is("--initial-cov")) {
      o.initial_cov = cli.numbers(2, 3);
      for (std::size_t k = 0; k < o.initial_cov.size(); ++k)
        if (!(o.initial_cov[k] >= 0.0 && std::isfinite(o.initial_cov[k])))
          failOutside(cli, k < 2 ? (k == 0 ? "XX" : "YY") : "AA", o.initial_cov[k],
                      k < 2 ? "[0, inf) m^2" : "[0, inf) rad^2");
    } else if (cli.is("--particles")) {
      o.particles = cli.integer(1, 10000000);
    } else if (cli.is("--seed")) {
      o.seed = cli.integer(0, 2147483647);
    } else if (cli.is("--no-bag")) {
      o.write_bag = false;
    } else if (cli.is("--smooth")) {
      o.smooth = true;
    } else if (cli.is("--waypoints")) {
      o.waypoints_path = cli.value();
    } else if (cli.is("--no-waypoints")) {
      o.no_waypoints = true;
    } else {
      cli.unknown();
    }
  }
  if (o.input.empty()) cli.fail("--input is required");
  if (o.out_dir.empty()) cli.fail("--out is required");
  if (o.format.empty()) {
    // A phone app's export says so in its header (a folder, or phyphox's one .csv file); other
    // inputs by their extension.
    o.format = pdr_driver::recogniseRecordingFormat(o.input, &o.recognised);
    if (o.format.empty())
      cli.fail("--format is required for '" + o.input +
               "' (not a .bag or .csv, nor recognised as a Sensor Logger or phyphox export or a "
               "GetSensorData logfile; a .zip must be unzipped first)");
  }
  if (o.format != "bag" && pdr_driver::findRecordingFormat(o.format) == nullptr)
    cli.fail("--format '" + o.format + "' is not bag, " + pdr_driver::recordingFormatNames());
  o.reading.check(o.format, cli);
  if (o.format == "bag" && o.reading.timeOffsetGiven())
    cli.fail("--time-offset applies to a recording file, not a bag (its stamps are its own)");
  // The files the run writes in --out (or removes, an earlier run's): none may be one it reads
  // (--input DIR/result.bag --out DIR truncated the bag before reading it).
  const pdr_driver::CsvImportOptions& csv = o.reading.options().csv;
  if (!o.waypoints_path.empty() && o.no_waypoints)
    cli.fail("--waypoints and --no-waypoints contradict each other");
  const std::vector<std::string> inputs = {o.input,           csv.gyro_file, csv.mag_file,
                                           csv.pressure_file, o.map_path,    o.calibration,
                                           o.building,        o.rule_base,   o.waypoints_path};
  std::vector<std::string> outputs;  // what the run writes in --out
  for (const char* file : {"steps.csv", "poses.csv", "result.bag", "smoothed.csv", "trajectory.png",
                           "waypoints.csv", "errors.csv"}) {
    outputs.push_back(o.out_dir + "/" + file);
    cli.refuseOverwriting("--out " + o.out_dir + "'s", outputs.back(), inputs);
  }
  if (!o.mag_offset_out.empty()) {
    cli.refuseOverwriting("--mag-offset-out", o.mag_offset_out, inputs);
    cli.refuseOverwriting("--mag-offset-out", o.mag_offset_out, outputs);
  }
  if (!o.building.empty()) applyBuilding(&o, cli);
  // The fuzzy base reads the strength of a sensor on the pelvis, which a phone in the hand does
  // not measure (site-1 phone walks come out 14 % long with it); the cadence is
  // placement-independent, so a phone's steps take the height model.
  if (o.step_model.empty()) {
    o.step_model = o.placement == "handheld" ? "height" : "fuzzy";
    if (o.step_model == "height" && o.height == 0.0) {
      o.height = pdr_fuzzy::StepLengthConfig::kReferenceHeight;
      std::fprintf(stderr,
                   "pdr_offline: handheld: step lengths from the height model for a %.2f m walker "
                   "(give --walker-height, or --step-model)\n",
                   o.height);
    }
  }
  if (!o.mag_offset.empty()) {
    if (!o.building.empty() && o.mag_hard_iron == "none")
      cli.fail("--mag-offset conflicts with --building " + o.building +
               " (its mag_hard_iron: none: its field constants are of readings with no offset "
               "taken)");
    if (o.mag_hard_iron == "none")
      cli.fail("--mag-offset and --mag-hard-iron none contradict each other");
    // The walk's offset known beforehand, or the running estimate's start.
    if (o.mag_hard_iron.empty()) o.mag_hard_iron = "walk";
  }
  if (o.mag_hard_iron.empty()) o.mag_hard_iron = "none";
  if (o.mag_offset_keep > 0 && o.mag_offset_out.empty())
    cli.fail("--mag-offset-keep applies to --mag-offset-out");
  if (!o.mag_offset_out.empty() && o.mag_hard_iron == "none")
    cli.fail(
        "--mag-offset-out writes the offset of --mag-hard-iron walk or running: none has "
        "none");
  if (o.mag_prior_time >= 0.0 && (o.mag_hard_iron != "running" || o.mag_offset.empty()))
    cli.fail(
        "--mag-prior-time weighs --mag-offset as the start of --mag-hard-iron running: give "
        "both");
  if (o.mag_hard_iron != "none" && !o.use_mag && o.mag_observation.empty())
    cli.fail((o.mag_offset.empty() ? "--mag-hard-iron " + o.mag_hard_iron : "--mag-offset") +
             ": nothing in the run reads the field (give --magnetometer or --mag-observation)");
  if (!o.rule_base.empty() && o.step_model != "fuzzy")
    cli.fail("--step-length applies to --step-model fuzzy");
  if (o.step_constant > 0.0 && o.step_model != "kim" && o.step_model != "weinberg" &&
      o.step_model != "constant")
    cli.fail("--step-constant applies to --step-model kim, weinberg or constant" +
             std::string(o.step_model == "height" ? " (height: --walker-height)" : ""));
  if (o.map_path.empty() && (o.floor != 0 || o.particles > 0 || !o.initial_cov.empty() ||
                             !o.heading_prior.empty() || !o.mag_observation.empty()))
    cli.fail(
        "--floor, --particles, --initial-cov, --heading-prior and --mag-observation need --map");
  if (o.start_at_waypoint && !o.initial.empty())
    cli.fail("--start-at-waypoint and --initial-pose both set the start: give one");
  if (o.start_at_waypoint && o.no_waypoints)
    cli.fail("--start-at-waypoint needs the surveyed points --no-waypoints turns off");
  if (!o.initial_cov.empty() && o.initial.empty() && !o.start_at_waypoint)
    cli.fail(
        "--initial-cov needs --initial-pose or --start-at-waypoint (without them the filter "
        "starts uniformly over free space)");
  if (o.initial_cov.size() == 3 && o.initial.size() < 3)
    cli.fail(
        "--initial-cov's third value (the yaw variance) needs --initial-pose X,Y,YAW "
        "(without YAW the start heading is unknown)");
  if (o.map_path.empty() && o.smooth)
    cli.fail(
        "--smooth needs --map: it smooths the particle filter's track, and without a map there is "
        "no filter (poses.csv is dead reckoning)");
  if (!o.use_mag && (o.mag_initial_yaw || o.mag_gain >= 0.0))
    cli.fail("--mag-initial-yaw and --mag-gain need --magnetometer");
  if (o.climb_length_sigma >= 0.0 && !o.barometer)
    cli.fail("--climb-length-sigma needs --barometer (the climb is read from the pressure)");
  if (o.barometer) {
    const std::string ext = std::filesystem::path(o.map_path).extension().string();
    if (ext != ".bt" && ext != ".ot")
      cli.fail("--barometer needs an OctoMap --map (.bt or .ot) whose --floor-bounds slice it " +
               std::string("into floors") +
               (o.map_path.empty() ? "" : ", not '" + o.map_path + "'"));
    const pdr_driver::RecordingFormat* f = pdr_driver::findRecordingFormat(o.format);
    if (f != nullptr && f->pressure == nullptr) {
      std::string with;  // the formats that may hold it
      for (const pdr_driver::RecordingFormat& g : pdr_driver::recordingFormats())
        if (g.pressure != nullptr) with += std::string(", ") + g.name;
      cli.fail("--barometer: --format " + o.format + " recordings have no pressure (a bag's " +
               o.pressure_topic + " has it, and --format " + with.substr(2) + " may)");
    }
  }

  return o;
}

offline::OfflineConfig configure(const Options& o, pdr_driver::CommandLine& cli,
                                 std::shared_ptr<const OccupancyGrid>* map) {
  offline::OfflineConfig config;
  try {
    auto& pc = config.pipeline;
    pc = pdr_fusion::pipelineDefaults(pdr_fusion::placementFromString(o.placement, "--placement"));
    if (!o.method.empty()) pc.steps.method = pdr_fusion::stepMethodFromString(o.method, "--method");
    pc.forward_axis = o.forward;
    pc.heading.use_magnetometer = o.use_mag;
    pc.heading.mag_initial_yaw = o.mag_initial_yaw;
    if (o.mag_gain >= 0.0) pc.heading.mag_gain = o.mag_gain;
    if (o.mag_hard_iron == "running") pc.heading.mag_hard_iron = pdr_fusion::MagHardIron::Running;
    if (o.mag_prior_time >= 0.0) pc.heading.mag_hard_iron_running.prior_time = o.mag_prior_time;
    config.walls.crossing_weight = o.wall_crossing;
    config.walls.unknown_depth_sigma = o.unknown_depth_sigma;
    if (!o.heading_prior.empty()) {
      config.filter.heading_offset_prior = true;
      config.filter.heading_offset_mean = o.heading_prior[0];
      config.filter.heading_offset_sigma = o.heading_prior[1];
    }
    if (!o.mag_observation.empty()) {
      config.filter.mag_observation = true;
      config.filter.mag_north_yaw = o.mag_observation[0];
      config.filter.mag_sigma = o.mag_observation[1];
    }
    if (!o.calibration.empty()) {
      // The file is an input: one that cannot be read or is malformed exits 1, as --map does.
      const auto loaded = pdr_fusion::calibration::loadCalibrationFile(o.calibration);
      if (!loaded) {
        std::fprintf(stderr, "pdr_offline: --calibration: %s\n", loaded.error().message.c_str());
        std::exit(1);
      }
      const auto& c = loaded.value();
      // The attitude node's loader: both models and the fitted gyro frame rotation.
      for (const std::string& missing : pdr_fusion::calibration::applyCalibration(c, pc)) {
        std::fprintf(stderr, "pdr_offline: %s has no %s section: that triad is used as it is\n",
                     o.calibration.c_str(), missing.c_str());
      }
    }
    pdr_fusion::validate(pc);
    config.step_length.model = o.step_model;
    config.step_length.rule_base =
        o.rule_base.empty() && o.step_model == "fuzzy" ? defaultRuleBase() : o.rule_base;
    config.step_length.walker_height = o.height;
    if (o.step_constant > 0.0) offline::setStepConstant(&config.step_length, o.step_constant);
    if (!o.initial.empty()) {
      config.initial.has_position = true;
      config.initial.x = o.initial[0];
      config.initial.y = o.initial[1];
      config.initial.has_yaw = o.initial.size() == 3;
      if (config.initial.has_yaw) config.initial.yaw = o.initial[2];
      if (!o.initial_cov.empty()) {
        config.initial.cov_xx = o.initial_cov[0];
        config.initial.cov_yy = o.initial_cov[1];
        if (o.initial_cov.size() == 3) config.initial.cov_aa = o.initial_cov[2];
      }
    }
    if (o.particles > 0) {
      config.filter.max_particles = static_cast<int>(o.particles);
      config.filter.min_particles =
          std::min(config.filter.min_particles, config.filter.max_particles);
    }
    config.seed = static_cast<std::uint64_t>(o.seed);
    config.filter.keep_lineage = o.smooth;
    if (!o.map_path.empty()) {
      for (std::size_t k = 1; k < o.floor_bounds.size(); ++k)
        if (!(o.floor_bounds[k] > o.floor_bounds[k - 1]))
          cli.fail("--floor-bounds must be ascending");
      if (o.floor + 1 >= static_cast<long>(o.floor_bounds.size()))
        cli.fail("--floor: '" + std::to_string(o.floor) + "' is outside [0, " +
                 std::to_string(o.floor_bounds.size() - 2) + "] (--floor-bounds gives " +
                 std::to_string(o.floor_bounds.size() - 1) +
                 (o.floor_bounds.size() == 2 ? " floor)" : " floors)"));
      config.floor = static_cast<int>(o.floor);
      io::LoadOptions map_options;
      map_options.flatten_alpha = o.flatten_alpha;
      std::vector<std::string> notes;
      *map = std::make_shared<OccupancyGrid>(io::loadAnyMap(
          o.map_path, o.floor_bounds[o.floor], o.floor_bounds[o.floor + 1], map_options, &notes));
      for (const std::string& n : notes) std::fprintf(stderr, "pdr_offline: note: %s\n", n.c_str());
      if (o.barometer) {
        // floor_tracker's parameters at their defaults, floor_bounds and the start floor as
        // map_loader's (the node reads the same FloorTrackerConfig defaults).
        FloorTrackerConfig ft;  // (start_floor: --floor, as config.floor)
        ft.floor_bounds = o.floor_bounds;
        ft.start_floor = static_cast<int>(o.floor);
        config.floor_tracker = ft;
        parseMapSwitchMode(o.map_switch, &config.map_switch);
        if (o.climb_length_sigma >= 0.0) config.climb.length_sigma_ratio = o.climb_length_sigma;
        const std::string path = o.map_path;
        const std::vector<double> bounds = o.floor_bounds;
        config.floor_map = [path, bounds, map_options](int floor) {
          try {
            return std::make_shared<const OccupancyGrid>(
                io::loadAnyMap(path, bounds[floor], bounds[floor + 1], map_options, nullptr));
          } catch (const io::MapError& e) {
            throw std::runtime_error("--map: floor " + std::to_string(floor) + ": " + e.what());
          }
        };
      }
    }
  } catch (const pdr_fusion::ConfigError& e) {
    cli.fail(e.what());
  } catch (const io::MapError& e) {
    std::fprintf(stderr, "pdr_offline: --map: %s\n", e.what());
    std::exit(1);
  } catch (const std::runtime_error& e) {
    cli.fail(e.what());
  }
  return config;
}

}  // namespace offline_tool
}  // namespace pdr_localization
