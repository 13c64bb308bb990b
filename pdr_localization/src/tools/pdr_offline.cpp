// pdr_offline: the whole live pipeline (attitude, steps, step length, particle filter on a map)
// on a recording, without a ROS master (OfflineRunner, the nodes' cores chained as their topics
// chain them). Writes into --out DIR:
//   steps.csv       t,length,frequency,strength,heading,vertical_p2p   (one row per step; t in the
//                   input's own time base [s], length [m], frequency [Hz], strength [m/s],
//                   heading [rad, ENU yaw, the heading source's frame; nan when unavailable],
//                   vertical_p2p [m/s^2])
//   poses.csv       t,x,y,yaw,var_x,var_y,var_yaw  (the start, then one row per step: the filter's
//                   estimate with --map, dead reckoning without; map frame)
//   result.bag      imu/data_raw, pdr/steps, pdr/pose, particlecloud, pdr/path, /tf (map -> odom
//                   -> base_link) and the latched map, for rviz (rosbag play --clock)
//   trajectory.png  the map, the estimate, dead reckoning and the particles at a few moments
//   smoothed.csv    t,x,y,yaw  (--smooth: the filter's track smoothed over the whole input, the
//                   rows of poses.csv; also pdr/smoothed_path in result.bag, violet in the plot)
#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <pdr_msgs/Step.h>
#include <ros/package.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <std_msgs/Float64.h>
#include <tf2_msgs/TFMessage.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "pdr_driver/command_line.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_driver/ros/bag_input.h"
#include "pdr_fusion/building/building_params.h"
#include "pdr_fusion/calibration/calibration_io.h"
#include "pdr_fusion/config_error.h"
#include "pdr_fusion/ros/imu_mag_sync.h"
#include "pdr_fuzzy/rule_base_io.h"
#include "pdr_localization/io/building_yaml.h"
#include "pdr_localization/io/map_io.h"
#include "pdr_localization/io/trajectory_plot.h"
#include "pdr_localization/offline/offline_runner.h"
#include "pdr_localization/offline/survey_pipeline.h"
#include "pdr_localization/ros/conversions.h"
#include "result_bag.h"
#include "run_record.h"

namespace {

using namespace pdr_localization;

const char* kUsage =
    "usage: pdr_offline --input REC --format bag|csv|indoor-location --out DIR [options]\n"
    "  --input REC            a ROS bag (sensor_msgs/Imu on imu/data_raw) or a CSV file with a\n"
    "                         header naming t, ax ay az, optional gx gy gz, mx my mz\n"
    "  --format bag|csv|indoor-location  (default: from the file extension, .bag or .csv;\n"
    "                         indoor-location: a Microsoft Indoor Location Competition trace,\n"
    "                         as ./pdr import reads it)\n"
    "  CSV options, as ./pdr import:\n"
    "%s"
    "  --out DIR              output folder (created): steps.csv, poses.csv, result.bag,\n"
    "                         trajectory.png\n"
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
    "  --imu-topic T, --mag-topic T   bag topics (default imu/data_raw, imu/mag)\n"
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
    "  --flatten-alpha        composite the map image's transparent pixels over white first\n"
    "                         (map_server reads them by their colour, often black: walls)\n"
    "  --initial-pose X,Y[,YAW]   start [m, m, rad] in the map frame; without YAW the start\n"
    "                         heading is unknown; without the option the filter starts\n"
    "                         uniformly over free space (dead reckoning starts at 0,0,0)\n"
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
    "                         smoothed.csv (t,x,y,yaw, the rows of poses.csv), the violet line\n"
    "                         in trajectory.png, pdr/smoothed_path in result.bag. Memory: at\n"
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

// The command line, read and checked.
struct Options {
  std::string input, format, out_dir, placement = "waist", calibration, method, map_path;
  std::string imu_topic = "imu/data_raw", mag_topic = "imu/mag";
  pdr_driver::CsvImportOptions csv_options;
  std::string first_csv_option;       // for the error when the input is not a CSV
  std::string step_model, rule_base;  // model: default by placement (below)
  double height = 0.0;
  double step_constant = 0.0;  // 0: the model's default
  std::string building;
  bool placement_given = false;
  bool use_mag = false, write_bag = true, flatten_alpha = false, mag_initial_yaw = false;
  bool smooth = false;
  double mag_gain = -1.0;
  std::vector<double> heading_prior;
  std::vector<double> mag_observation;  // north yaw, sigma
  double wall_crossing = 0.0, unknown_depth_sigma = 0.0;
  long floor = 0, particles = -1, seed = 0;
  std::vector<double> floor_bounds{0.0, 2.0}, initial;
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  bool forward_auto = false;
};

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

// Reads and checks the arguments; exits 2 with a message on a bad one.
Options parseOptions(pdr_driver::CommandLine& cli) {
  Options o;
  while (cli.next()) {
    if (cli.is("--input")) {
      o.input = cli.value();
    } else if (cli.is("--format")) {
      o.format = cli.value();
    } else if (cli.is("--out")) {
      o.out_dir = cli.value();
    } else if (pdr_driver::isCsvOption(cli.arg())) {
      const std::string option = cli.arg();
      std::string error;
      pdr_driver::applyCsvOption(option, cli.value(), o.csv_options, &error);
      if (!error.empty()) cli.fail(error);
      if (o.first_csv_option.empty()) o.first_csv_option = option;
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
    } else if (cli.is("--particles")) {
      o.particles = cli.integer(1, 10000000);
    } else if (cli.is("--seed")) {
      o.seed = cli.integer(0, 2147483647);
    } else if (cli.is("--no-bag")) {
      o.write_bag = false;
    } else if (cli.is("--smooth")) {
      o.smooth = true;
    } else {
      cli.unknown();
    }
  }
  if (o.input.empty()) cli.fail("--input is required");
  if (o.out_dir.empty()) cli.fail("--out is required");
  if (o.format.empty()) {
    const std::string ext = std::filesystem::path(o.input).extension().string();
    o.format = ext == ".bag" ? "bag" : ext == ".csv" ? "csv" : "";
    if (o.format.empty()) cli.fail("--format is required for '" + o.input + "'");
  }
  if (o.format != "bag" && o.format != "csv" && o.format != "indoor-location")
    cli.fail("--format '" + o.format + "' is not bag, csv or indoor-location");
  if (o.format != "csv" && !o.first_csv_option.empty())
    cli.fail(o.first_csv_option + " applies to --format csv");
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
  if (!o.rule_base.empty() && o.step_model != "fuzzy")
    cli.fail("--step-length applies to --step-model fuzzy");
  if (o.step_constant > 0.0 && o.step_model != "kim" && o.step_model != "weinberg" &&
      o.step_model != "constant")
    cli.fail("--step-constant applies to --step-model kim, weinberg or constant" +
             std::string(o.step_model == "height" ? " (height: --walker-height)" : ""));
  if (o.map_path.empty() &&
      (o.floor != 0 || o.particles > 0 || !o.heading_prior.empty() || !o.mag_observation.empty()))
    cli.fail("--floor, --particles, --heading-prior and --mag-observation need --map");
  if (o.map_path.empty() && o.smooth)
    cli.fail(
        "--smooth needs --map: it smooths the particle filter's track, and without a map there is "
        "no filter (poses.csv is dead reckoning)");
  if (!o.use_mag && (o.mag_initial_yaw || o.mag_gain >= 0.0))
    cli.fail("--mag-initial-yaw and --mag-gain need --magnetometer");

  return o;
}

// The runner's configuration and the map, from the options; exits 2 on a bad option value,
// 1 when the map cannot be loaded.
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
      io::LoadOptions map_options;
      map_options.flatten_alpha = o.flatten_alpha;
      std::vector<std::string> notes;
      *map = std::make_shared<OccupancyGrid>(io::loadAnyMap(
          o.map_path, o.floor_bounds[o.floor], o.floor_bounds[o.floor + 1], map_options, &notes));
      for (const std::string& n : notes) std::fprintf(stderr, "pdr_offline: note: %s\n", n.c_str());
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

// Feeds the recording's samples in order to feed(sample, its bag message or null), after one
// call of span(first, last stamp); progress(fraction done). Returns the samples fed; throws
// std::runtime_error naming the input.
std::size_t readInput(
    const Options& o, const std::function<void(double, double)>& span,
    const std::function<void(const pdr_fusion::ImuSample&, const sensor_msgs::Imu*)>& feed,
    const std::function<void(double)>& progress) {
  std::size_t n = 0;
  if (o.format != "bag") {
    const pdr_driver::ReadResult r = o.format == "csv"
                                         ? pdr_driver::readImuCsv(o.input, o.csv_options)
                                         : pdr_driver::readIndoorLocationTrace(o.input, nullptr);
    if (!r.ok) throw std::runtime_error(r.error);
    for (const auto& note : r.notes) std::fprintf(stderr, "pdr_offline: %s\n", note.c_str());
    if (!r.samples.empty()) span(r.samples.front().t, r.samples.back().t);
    for (const pdr_driver::ImuSample& x : r.samples) {
      pdr_fusion::ImuSample s;
      s.t = x.t;
      s.accel = x.accel;
      if (x.has_gyro) s.gyro = x.gyro;
      if (x.has_mag) s.mag = x.mag;  // heading aiding only with --magnetometer
      feed(s, nullptr);
      if (++n % 1000 == 0) progress(static_cast<double>(n) / r.samples.size());
    }
  } else {
    rosbag::Bag in;
    try {
      pdr_driver::openBagForReading(in, o.input);
    } catch (const rosbag::BagException& e) {
      throw std::runtime_error(o.input + ": " + e.what());
    }
    // The field read ahead and paired with the IMU samples by stamp, as the nodes pair them.
    pdr_fusion::ros_layer::MagBuffer mags(0.1, 0);
    for (const rosbag::MessageInstance& m : rosbag::View(in, rosbag::TopicQuery(o.mag_topic))) {
      if (auto mag = m.instantiate<sensor_msgs::MagneticField>()) mags.add(mag);
    }
    rosbag::View view(in, rosbag::TopicQuery(o.imu_topic));
    const double t_begin = view.getBeginTime().toSec(), t_end = view.getEndTime().toSec();
    span(t_begin, t_end);
    const double duration = std::max(1e-9, t_end - t_begin);
    std::size_t not_imu = 0;
    for (const rosbag::MessageInstance& m : view) {
      auto imu = m.instantiate<sensor_msgs::Imu>();
      if (!imu) {
        ++not_imu;
        continue;
      }
      // attitude_node::onImu
      pdr_fusion::ImuSample s;
      s.t = imu->header.stamp.toSec();
      s.accel = Eigen::Vector3d(imu->linear_acceleration.x, imu->linear_acceleration.y,
                                imu->linear_acceleration.z);
      if (imu->angular_velocity_covariance[0] != -1.0)
        s.gyro = Eigen::Vector3d(imu->angular_velocity.x, imu->angular_velocity.y,
                                 imu->angular_velocity.z);
      s.mag = mags.at(imu->header.stamp);  // heading aiding only with --magnetometer
      feed(s, imu.get());
      if (++n % 1000 == 0) progress((m.getTime().toSec() - t_begin) / duration);
    }
    if (not_imu > 0)
      std::fprintf(stderr, "pdr_offline: %s: %zu messages on %s are not sensor_msgs/Imu, skipped\n",
                   o.input.c_str(), not_imu, o.imu_topic.c_str());
    if (n == 0) throw std::runtime_error(o.input + ": no sensor_msgs/Imu on " + o.imu_topic);
  }
  return n;
}

// trajectory.png: over the map, or over a blank grid around the paths without one; the
// particles at the snapshots in darkening shades, dead reckoning (blue), the estimate (red), the
// smoothed track (violet, --smooth).
void writeTrajectoryPng(const std::string& path, const OccupancyGrid* map,
                        const std::vector<Eigen::Vector2d>& estimate_path,
                        const std::vector<Eigen::Vector2d>& dr_path,
                        const std::vector<std::vector<Eigen::Vector2d>>& snapshots,
                        const std::vector<Eigen::Vector2d>& smoothed_path) {
  OccupancyGrid grid;
  if (map) {
    grid = *map;
  } else {
    Eigen::Vector2d lo = estimate_path.empty() ? Eigen::Vector2d::Zero() : estimate_path[0];
    Eigen::Vector2d hi = lo;
    for (const auto& p : estimate_path) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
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
  if (!estimate_path.empty()) {
    plot.drawMarker(estimate_path.front(), {0, 120, 0}, 8);
    plot.drawMarker(estimate_path.back(), {220, 20, 60}, 8);
  }
  io::writePng(path, plot.image());
}

// The run's counters on stderr.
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

// Removes the outputs of an earlier run into the same folder that this run does not write (they
// would be taken for this run's), and says so; throws when one cannot be removed.
void removeStaleOutputs(const Options& o) {
  std::error_code ec;
  for (const auto& [file, written] : {std::pair<const char*, bool>{"result.bag", o.write_bag},
                                      std::pair<const char*, bool>{"smoothed.csv", o.smooth}}) {
    const std::string path = o.out_dir + "/" + file;
    if (written || !std::filesystem::exists(path, ec)) continue;
    if (!std::filesystem::remove(path, ec))
      throw std::runtime_error(path + " of an earlier run cannot be removed (" + ec.message() +
                               ")");
    std::fprintf(stderr, "pdr_offline: removed %s of an earlier run (this run writes none)\n",
                 path.c_str());
  }
}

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

// The run: the input through the runner into the outputs, then the summary. Throws
// std::runtime_error naming the input or the output file at fault.
void run(const Options& o, const std::shared_ptr<const OccupancyGrid>& map,
         offline::OfflineRunner& runner) {
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  removeStaleOutputs(o);
  offline_tool::RunTables tables(o.out_dir);
  const std::string bag_path = o.out_dir + "/result.bag";
  auto bagError = [&](const std::exception& e) {
    return std::runtime_error(bag_path + ": " + e.what());
  };
  std::unique_ptr<offline_tool::ResultBag> bag;
  try {
    bag = std::make_unique<offline_tool::ResultBag>(bag_path, o.write_bag);
  } catch (const std::exception& e) {
    throw bagError(e);
  }

  offline_tool::TrajectoryRecord record;
  record.snapshot(runner.filter());
  auto writePose = [&](const offline::OfflinePose& p) {
    tables.writePose(p);
    record.addPose(p, runner.deadReckoningInMap());
  };
  runner.on_oriented = [&](const pdr_fusion::PipelineOutput& out) { bag->writeOriented(out); };
  runner.on_step = [&](const offline::OfflineStep& s, const offline::OfflinePose& p) {
    tables.writeStep(s);
    writePose(p);
    bag->writeStep(s, p, runner.odometry(), runner.filter(), false);
    record.stepAt(s.t, runner.filter());
  };
  bool first = true;
  auto feed = [&](const pdr_fusion::ImuSample& s, const sensor_msgs::Imu* msg) {
    if (first) {
      offline::OfflinePose p0 = runner.pose();
      p0.t = s.t;
      writePose(p0);
      bag->setFirstTime(s.t);
      if (map) bag->writeMap(*map, s.t);
      first = false;
    }
    if (bag->enabled()) bag->writeImu(msg ? *msg : offline_tool::toImuMsg(s, bag->stampOf(s.t)));
    runner.addSample(s);
  };
  ProgressBar progress;
  std::size_t n = 0;
  try {
    n = readInput(
        o, [&](double t0, double t1) { record.setSpan(t0, t1); }, feed,
        [&](double f) { progress.show(f); });
  } catch (const std::exception&) {
    progress.clear();
    throw;
  }
  runner.finish();  // steps still held at the end of the input
  progress.clear();
  if (!runner.steps().empty()) record.snapshot(runner.filter());  // the particles at the end
  tables.close();

  std::vector<StampedPose2d> smoothed;
  if (o.smooth) {
    smoothed = runner.smoothedPoses();
    tables.writeSmoothed(smoothed);
    record.setSmoothed(smoothed);
  }
  try {
    if (o.smooth) bag->writeSmoothedPath(smoothed);
    bag->finish();
  } catch (const std::exception& e) {
    throw bagError(e);
  }
  const std::string png = o.out_dir + "/trajectory.png";
  try {
    writeTrajectoryPng(png, map.get(), record.estimate, record.dead_reckoning, record.snapshots,
                       record.smoothed);
  } catch (const std::exception& e) {
    throw std::runtime_error(png + ": " + e.what());
  }
  printSummary(runner, n, o.out_dir);
}

}  // namespace

// --forward-axis auto: a first pass of the input through the fusion pipeline alone; the forward
// axis it estimated goes into `config`. Exits 1 when the walk does not determine it.
void estimateForwardAxis(const Options& o, offline::OfflineConfig& config) {
  pdr_fusion::FusionPipeline pipeline(config.pipeline);
  try {
    readInput(
        o, [](double, double) {},
        [&](const pdr_fusion::ImuSample& s, const sensor_msgs::Imu*) { pipeline.process(s); },
        [](double) {});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pdr_offline: %s\n", e.what());
    std::exit(1);
  }
  const pdr_fusion::ForwardAxisEstimate& e = pipeline.forwardAxisEstimator().estimate();
  if (!e.known) {
    std::fprintf(stderr,
                 "pdr_offline: --forward-axis auto: the walk does not determine the forward axis "
                 "(%llu windows of walking, %.1f s; axis standard error %.1f deg, at most %.1f; "
                 "sign score %.1f, at least %.1f; %llu windows dropped in turns): give "
                 "--forward-axis X,Y,Z\n",
                 static_cast<unsigned long long>(e.windows), e.walking_time, e.sigma * 180.0 / M_PI,
                 config.pipeline.forward_estimate.max_sigma * 180.0 / M_PI, e.sign_score,
                 config.pipeline.forward_estimate.min_sign_score,
                 static_cast<unsigned long long>(e.turn_windows));
    std::exit(1);
  }
  config.pipeline.forward_axis = e.axis;
  std::fprintf(stderr,
               "pdr_offline: --forward-axis auto: %.4f,%.4f,%.4f (standard error %.1f deg, sign "
               "score %.1f, from %.1f s of walking)\n",
               e.axis.x(), e.axis.y(), e.axis.z(), e.sigma * 180.0 / M_PI, e.sign_score,
               e.walking_time);
}

int main(int argc, char** argv) {
  std::string usage = kUsage;
  usage.replace(usage.find("%s"), 2, pdr_driver::kCsvOptionsHelp);
  pdr_driver::CommandLine cli("pdr_offline", argc, argv, usage);
  cli.repeatable({"--column"});
  const Options o = parseOptions(cli);
  std::shared_ptr<const OccupancyGrid> map;
  offline::OfflineConfig config = configure(o, cli, &map);
  if (o.forward_auto) estimateForwardAxis(o, config);
  std::unique_ptr<offline::OfflineRunner> runner;
  try {
    runner = std::make_unique<offline::OfflineRunner>(config, map);
  } catch (const pdr_fuzzy::RuleBaseError& e) {
    std::fprintf(stderr, "pdr_offline: --step-length: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    cli.fail(e.what());
  }
  try {
    run(o, map, *runner);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pdr_offline: %s\n", e.what());
    return 1;
  }
  return 0;
}
