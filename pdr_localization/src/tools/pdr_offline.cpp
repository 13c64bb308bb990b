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
#include <iostream>
#include <string>
#include <vector>

#include "pdr_driver/command_line.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_fusion/calibration/calibration_io.h"
#include "pdr_fusion/config_error.h"
#include "pdr_fuzzy/rule_base_io.h"
#include "pdr_localization/io/map_io.h"
#include "pdr_localization/io/trajectory_plot.h"
#include "pdr_localization/offline/offline_runner.h"
#include "pdr_localization/ros/conversions.h"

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
    "  --forward-axis X,Y,Z   body axis whose horizontal projection is forward (overrides it)\n"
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
    "  --wall-crossing-weight W   [0, 1) weight factor of a step through a wall (default 0:\n"
    "                         walls are impassable; particle_filter ~wall_crossing_weight)\n"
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

// Writes the outputs for rviz as the live nodes publish them.
class ResultBag {
 public:
  ResultBag(const std::string& path, bool enabled) : enabled_(enabled) {
    if (enabled_) bag_.open(path, rosbag::bagmode::Write);
  }
  bool enabled() const { return enabled_; }
  // ROS time must be > 0: a recording whose time starts at t0 <= 0 (a CSV from 0) is shifted by
  // 1 - t0 in the bag (the CSVs keep the input's own times).
  void setFirstTime(double t0) { offset_ = t0 > 0.0 ? 0.0 : 1.0 - t0; }
  ros::Time stampOf(double t) const { return ros::Time(t + offset_); }
  void writeMap(const OccupancyGrid& grid, double t) {
    if (!enabled_) return;
    const ros::Time stamp = stampOf(t);
    auto msg = ros_conv::toMsg(grid, "map", stamp);
    auto header = boost::make_shared<ros::M_string>();
    // A connection header of our own (for latching) must also carry what rosbag would have
    // written: without type, md5sum and definition, rosbag play and rosbag info reject the bag.
    using Grid = nav_msgs::OccupancyGrid;
    (*header)["type"] = ros::message_traits::datatype<Grid>();
    (*header)["md5sum"] = ros::message_traits::md5sum<Grid>();
    (*header)["message_definition"] = ros::message_traits::definition<Grid>();
    (*header)["latching"] = "1";
    (*header)["callerid"] = "/pdr_offline";
    bag_.write("map", stamp, msg, header);
  }
  void writeImu(const sensor_msgs::Imu& m) {
    if (enabled_) bag_.write("imu/data_raw", m.header.stamp, m);
  }
  // imu/data as attitude_node publishes it (orientation body -> ENU, calibrated rates and
  // acceleration) and step_node's moving index and forward velocity, so replays and
  // ./pdr report show the attitude and the step detection too.
  void writeOriented(const pdr_fusion::PipelineOutput& o) {
    if (!enabled_) return;
    sensor_msgs::Imu m;
    m.header.stamp = stampOf(o.t);
    m.header.frame_id = "imu_link";
    m.orientation.w = o.orientation.w();
    m.orientation.x = o.orientation.x();
    m.orientation.y = o.orientation.y();
    m.orientation.z = o.orientation.z();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        m.orientation_covariance[3 * r + c] = o.orientation_covariance(r, c);
    m.angular_velocity.x = o.gyro.x();
    m.angular_velocity.y = o.gyro.y();
    m.angular_velocity.z = o.gyro.z();
    m.linear_acceleration.x = o.accel.x();
    m.linear_acceleration.y = o.accel.y();
    m.linear_acceleration.z = o.accel.z();
    bag_.write("imu/data", m.header.stamp, m);
    // step_node's debug topics (the report's step figure draws them).
    std_msgs::Float64 v;
    v.data = o.moving_index;
    bag_.write("pdr/moving_index", m.header.stamp, v);
    v.data = o.forward_velocity;
    bag_.write("pdr/forward_velocity", m.header.stamp, v);
  }
  void writeStep(const offline::OfflineStep& s, const offline::OfflinePose& p,
                 const DeadReckoning& odom, const ParticleFilter* filter, bool last) {
    if (!enabled_) return;
    const ros::Time stamp = stampOf(s.t);
    pdr_msgs::Step step;
    step.event.header.stamp = stamp;
    step.event.header.frame_id = "imu_link";
    step.event.index = s.index;
    step.event.period = s.period;
    step.event.frequency = s.frequency;
    step.event.frequency_variance = s.frequency_variance;
    step.event.strength = s.strength;
    step.event.strength_variance = s.strength_variance;
    step.event.vertical_p2p = s.vertical_p2p;
    step.event.heading = s.heading;
    step.event.heading_variance = s.heading_variance;
    step.event.heading_valid = s.heading_valid;
    step.length = s.length;
    step.length_variance = s.length_variance;
    bag_.write("pdr/steps", stamp, step);

    geometry_msgs::PoseWithCovarianceStamped pose;
    pose.header.stamp = stamp;
    pose.header.frame_id = "map";
    pose.pose.pose = ros_conv::pose2d(p.x, p.y, p.yaw);
    const int idx[3] = {0, 1, 5};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) pose.pose.covariance[idx[r] * 6 + idx[c]] = p.covariance(r, c);
    bag_.write("pdr/pose", stamp, pose);

    if (filter) {
      // At most kCloudPoints living particles (evenly strided) per step keep the bag small.
      geometry_msgs::PoseArray cloud;
      cloud.header = pose.header;
      const auto& ps = filter->particles();
      const std::size_t stride = std::max<std::size_t>(1, ps.size() / kCloudPoints);
      for (std::size_t k = 0; k < ps.size(); k += stride) {
        if (!(ps[k].weight > 0.0)) continue;  // killed by a wall at this step
        cloud.poses.push_back(
            ros_conv::pose2d(ps[k].x, ps[k].y, filter->referenceHeading() + ps[k].heading_offset));
      }
      bag_.write("particlecloud", stamp, cloud);
    }

    geometry_msgs::PoseStamped ps;
    ps.header = pose.header;
    ps.pose = pose.pose.pose;
    path_.header = pose.header;
    path_.poses.push_back(ps);
    // The whole path every kPathEvery steps and at the end (not every step: the bag would grow
    // with the square of the walk).
    if (++steps_ % kPathEvery == 0 || last) bag_.write("pdr/path", stamp, path_);

    // map -> odom as the particle filter computes it, odom -> base_link as dead reckoning.
    const double dyaw = p.yaw - odom.heading();
    const double c = std::cos(dyaw), sn = std::sin(dyaw);
    tf2_msgs::TFMessage tf;
    geometry_msgs::TransformStamped mo;
    mo.header.stamp = stamp;
    mo.header.frame_id = "map";
    mo.child_frame_id = "odom";
    mo.transform.translation.x = p.x - (c * odom.x() - sn * odom.y());
    mo.transform.translation.y = p.y - (sn * odom.x() + c * odom.y());
    mo.transform.rotation = ros_conv::yawToQuaternion(dyaw);
    tf.transforms.push_back(mo);
    geometry_msgs::TransformStamped ob;
    ob.header.stamp = stamp;
    ob.header.frame_id = "odom";
    ob.child_frame_id = "base_link";
    ob.transform.translation.x = odom.x();
    ob.transform.translation.y = odom.y();
    ob.transform.rotation = ros_conv::yawToQuaternion(odom.heading());
    tf.transforms.push_back(ob);
    bag_.write("/tf", stamp, tf);
  }
  void finish() {
    if (!enabled_) return;
    if (!path_.poses.empty() && steps_ % kPathEvery != 0)
      bag_.write("pdr/path", path_.header.stamp, path_);
    bag_.close();
  }

 private:
  static constexpr std::size_t kCloudPoints = 1000;
  static constexpr long kPathEvery = 10;
  bool enabled_;
  double offset_ = 0.0;
  rosbag::Bag bag_;
  nav_msgs::Path path_;
  long steps_ = 0;
};

sensor_msgs::Imu toImuMsg(const pdr_fusion::ImuSample& s, const ros::Time& stamp) {
  sensor_msgs::Imu m;
  m.header.stamp = stamp;
  m.header.frame_id = "imu_link";
  m.orientation_covariance[0] = -1.0;
  m.linear_acceleration.x = s.accel.x();
  m.linear_acceleration.y = s.accel.y();
  m.linear_acceleration.z = s.accel.z();
  if (s.gyro) {
    m.angular_velocity.x = s.gyro->x();
    m.angular_velocity.y = s.gyro->y();
    m.angular_velocity.z = s.gyro->z();
  } else {
    m.angular_velocity_covariance[0] = -1.0;
  }
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  using pdr_localization::offline::OfflineConfig;
  std::string input, format, out_dir, placement = "waist", calibration, method, map_path;
  std::string imu_topic = "imu/data_raw", mag_topic = "imu/mag";
  pdr_driver::CsvImportOptions csv_options;
  std::string first_csv_option;       // for the error when the input is not a CSV
  std::string step_model, rule_base;  // model: default by placement (below)
  double height = 0.0;
  bool use_mag = false, write_bag = true, flatten_alpha = false, mag_initial_yaw = false;
  double mag_gain = -1.0;
  std::vector<double> heading_prior;
  double wall_crossing = 0.0;
  long floor = 0, particles = -1, seed = 0;
  std::vector<double> floor_bounds{0.0, 2.0}, initial;
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  std::string usage = kUsage;
  usage.replace(usage.find("%s"), 2, pdr_driver::kCsvOptionsHelp);
  pdr_driver::CommandLine cli("pdr_offline", argc, argv, usage);
  while (cli.next()) {
    if (cli.is("--input")) {
      input = cli.value();
    } else if (cli.is("--format")) {
      format = cli.value();
    } else if (cli.is("--out")) {
      out_dir = cli.value();
    } else if (pdr_driver::isCsvOption(cli.arg())) {
      const std::string option = cli.arg();
      std::string error;
      pdr_driver::applyCsvOption(option, cli.value(), csv_options, &error);
      if (!error.empty()) cli.fail(error);
      if (first_csv_option.empty()) first_csv_option = option;
    } else if (cli.is("--placement")) {
      placement = cli.value();
    } else if (cli.is("--calibration")) {
      calibration = cli.value();
    } else if (cli.is("--walker-height")) {
      height = cli.number(0.5, 2.5);
    } else if (cli.is("--method")) {
      method = cli.value();
    } else if (cli.is("--imu-topic")) {
      imu_topic = cli.value();
    } else if (cli.is("--mag-topic")) {
      mag_topic = cli.value();
    } else if (cli.is("--magnetometer")) {
      use_mag = true;
    } else if (cli.is("--mag-initial-yaw")) {
      mag_initial_yaw = true;
    } else if (cli.is("--mag-gain")) {
      mag_gain = cli.number(0.0, 10.0);
    } else if (cli.is("--wall-crossing-weight")) {
      wall_crossing = cli.number(0.0, 1.0);
      if (wall_crossing == 1.0) cli.fail("--wall-crossing-weight must be below 1 (1: no walls)");
    } else if (cli.is("--heading-prior")) {
      heading_prior = cli.numbers(2);
      if (heading_prior[0] < -M_PI || heading_prior[0] > M_PI)
        cli.fail("--heading-prior mean " + std::to_string(heading_prior[0]) +
                 " rad is outside [-pi, pi]");
      if (!(heading_prior[1] > 0.0 && heading_prior[1] <= M_PI))
        cli.fail("--heading-prior sigma " + std::to_string(heading_prior[1]) +
                 " rad is outside (0, pi]");
    } else if (cli.is("--forward-axis")) {
      const std::vector<double> v = cli.numbers(3);
      forward = Eigen::Vector3d(v[0], v[1], v[2]);
    } else if (cli.is("--step-model")) {
      step_model = cli.value();
    } else if (cli.is("--step-length")) {
      rule_base = cli.value();
    } else if (cli.is("--map")) {
      map_path = cli.value();
    } else if (cli.is("--floor")) {
      floor = cli.integer(0, 1000);
    } else if (cli.is("--floor-bounds")) {
      floor_bounds = cli.numbers(2, pdr_driver::CommandLine::kNoLimit);
    } else if (cli.is("--flatten-alpha")) {
      flatten_alpha = true;
    } else if (cli.is("--initial-pose")) {
      initial = cli.numbers(2, 3);
    } else if (cli.is("--particles")) {
      particles = cli.integer(1, 10000000);
    } else if (cli.is("--seed")) {
      seed = cli.integer(0, 2147483647);
    } else if (cli.is("--no-bag")) {
      write_bag = false;
    } else {
      cli.unknown();
    }
  }
  if (input.empty()) cli.fail("--input is required");
  if (out_dir.empty()) cli.fail("--out is required");
  if (format.empty()) {
    const std::string ext = std::filesystem::path(input).extension().string();
    format = ext == ".bag" ? "bag" : ext == ".csv" ? "csv" : "";
    if (format.empty()) cli.fail("--format is required for '" + input + "'");
  }
  if (format != "bag" && format != "csv" && format != "indoor-location")
    cli.fail("--format '" + format + "' is not bag, csv or indoor-location");
  if (format != "csv" && !first_csv_option.empty())
    cli.fail(first_csv_option + " applies to --format csv");
  // The fuzzy base reads the strength of a sensor on the pelvis, which a phone in the hand does
  // not measure (site-1 phone walks come out 14 % long with it); the cadence is
  // placement-independent, so a phone's steps take the height model.
  if (step_model.empty()) {
    step_model = placement == "handheld" ? "height" : "fuzzy";
    if (step_model == "height" && height == 0.0) {
      height = pdr_fuzzy::StepLengthConfig::kReferenceHeight;
      std::fprintf(stderr,
                   "pdr_offline: handheld: step lengths from the height model for a %.2f m walker "
                   "(give --walker-height, or --step-model)\n",
                   height);
    }
  }
  if (!rule_base.empty() && step_model != "fuzzy")
    cli.fail("--step-length applies to --step-model fuzzy");
  if (map_path.empty() && (floor != 0 || particles > 0 || !heading_prior.empty()))
    cli.fail("--floor, --particles and --heading-prior need --map");
  if (!use_mag && (mag_initial_yaw || mag_gain >= 0.0))
    cli.fail("--mag-initial-yaw and --mag-gain need --magnetometer");

  OfflineConfig config;
  std::shared_ptr<const OccupancyGrid> map;
  try {
    auto& pc = config.pipeline;
    pc = pdr_fusion::pipelineDefaults(pdr_fusion::placementFromString(placement, "--placement"));
    if (!method.empty()) pc.steps.method = pdr_fusion::stepMethodFromString(method, "--method");
    pc.forward_axis = forward;
    pc.heading.use_magnetometer = use_mag;
    pc.heading.mag_initial_yaw = mag_initial_yaw;
    if (mag_gain >= 0.0) pc.heading.mag_gain = mag_gain;
    config.walls.crossing_weight = wall_crossing;
    if (!heading_prior.empty()) {
      config.filter.heading_offset_prior = true;
      config.filter.heading_offset_mean = heading_prior[0];
      config.filter.heading_offset_sigma = heading_prior[1];
    }
    if (!calibration.empty()) {
      const auto loaded = pdr_fusion::calibration::loadCalibrationFile(calibration);
      if (!loaded) throw std::runtime_error(loaded.error().message);
      const auto& c = loaded.value();
      if (!c.accelerometer && !c.gyroscope)
        throw std::runtime_error(calibration +
                                 ": has neither an accelerometer nor a gyroscope section");
      // The attitude node's loader: both models and the fitted gyro frame rotation.
      for (const std::string& missing : pdr_fusion::calibration::applyCalibration(c, pc)) {
        std::fprintf(stderr, "pdr_offline: %s has no %s section: that triad is used as it is\n",
                     calibration.c_str(), missing.c_str());
      }
    }
    pdr_fusion::validate(pc);
    config.step_length.model = step_model;
    config.step_length.rule_base =
        rule_base.empty() && step_model == "fuzzy" ? defaultRuleBase() : rule_base;
    config.step_length.walker_height = height;
    if (!initial.empty()) {
      config.initial.has_position = true;
      config.initial.x = initial[0];
      config.initial.y = initial[1];
      config.initial.has_yaw = initial.size() == 3;
      if (config.initial.has_yaw) config.initial.yaw = initial[2];
    }
    if (particles > 0) {
      config.filter.max_particles = static_cast<int>(particles);
      config.filter.min_particles =
          std::min(config.filter.min_particles, config.filter.max_particles);
    }
    config.seed = static_cast<std::uint64_t>(seed);
    if (!map_path.empty()) {
      for (std::size_t k = 1; k < floor_bounds.size(); ++k)
        if (!(floor_bounds[k] > floor_bounds[k - 1])) cli.fail("--floor-bounds must be ascending");
      if (floor + 1 >= static_cast<long>(floor_bounds.size()))
        cli.fail("--floor " + std::to_string(floor) + " is outside [0, " +
                 std::to_string(floor_bounds.size() - 2) + "] (--floor-bounds)");
      io::LoadOptions map_options;
      map_options.flatten_alpha = flatten_alpha;
      std::vector<std::string> notes;
      map = std::make_shared<OccupancyGrid>(io::loadAnyMap(
          map_path, floor_bounds[floor], floor_bounds[floor + 1], map_options, &notes));
      for (const std::string& n : notes) std::fprintf(stderr, "pdr_offline: note: %s\n", n.c_str());
    }
  } catch (const pdr_fusion::ConfigError& e) {
    cli.fail(e.what());
  } catch (const io::MapError& e) {
    std::fprintf(stderr, "pdr_offline: --map: %s\n", e.what());
    return 1;
  } catch (const std::runtime_error& e) {
    cli.fail(e.what());
  }
  std::unique_ptr<offline::OfflineRunner> runner;
  try {
    runner = std::make_unique<offline::OfflineRunner>(config, map);
  } catch (const pdr_fuzzy::RuleBaseError& e) {
    std::fprintf(stderr, "pdr_offline: --step-length: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    cli.fail(e.what());
  }

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  std::ofstream steps_csv(out_dir + "/steps.csv"), poses_csv(out_dir + "/poses.csv");
  if (!steps_csv || !poses_csv) {
    std::fprintf(stderr, "pdr_offline: cannot write into %s\n", out_dir.c_str());
    return 1;
  }
  steps_csv << "t,length,frequency,strength,heading,vertical_p2p\n";
  poses_csv << "t,x,y,yaw,var_x,var_y,var_yaw\n";
  // 12 significant digits: 1e-10 m on a 100 m floor, 1e-9 s on stamps of 10^3 s.
  steps_csv.precision(12);
  poses_csv.precision(12);
  std::unique_ptr<ResultBag> bag;
  try {
    bag = std::make_unique<ResultBag>(out_dir + "/result.bag", write_bag);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pdr_offline: %s/result.bag: %s\n", out_dir.c_str(), e.what());
    return 1;
  }

  // Trajectories and particle snapshots for trajectory.png.
  std::vector<Eigen::Vector2d> estimate_path, dr_path;
  std::vector<std::vector<Eigen::Vector2d>> snapshots;
  auto snapshot = [&]() {
    if (!runner->filter()) return;
    std::vector<Eigen::Vector2d> pts;
    const auto& ps = runner->filter()->particles();
    const std::size_t stride = std::max<std::size_t>(1, ps.size() / 2000);
    for (std::size_t k = 0; k < ps.size(); k += stride) {
      if (ps[k].weight > 0.0) pts.emplace_back(ps[k].x, ps[k].y);  // the living (not in walls)
    }
    snapshots.push_back(std::move(pts));
  };
  snapshot();
  double t_begin = 0.0, t_end = 0.0;  // input span, for the snapshots at 1/3 and 2/3
  int next_snapshot = 1;
  bool first = true;
  auto writePose = [&](const offline::OfflinePose& p) {
    poses_csv << p.t << ',' << p.x << ',' << p.y << ',' << p.yaw << ',' << p.covariance(0, 0) << ','
              << p.covariance(1, 1) << ',' << p.covariance(2, 2) << '\n';
    estimate_path.emplace_back(p.x, p.y);
    dr_path.push_back(runner->deadReckoningInMap());
  };
  runner->on_oriented = [&](const pdr_fusion::PipelineOutput& o) { bag->writeOriented(o); };
  runner->on_step = [&](const offline::OfflineStep& s, const offline::OfflinePose& p) {
    steps_csv << s.t << ',' << s.length << ',' << s.frequency << ',' << s.strength << ',';
    if (s.heading_valid) {
      steps_csv << s.heading;
    } else {
      steps_csv << "nan";
    }
    steps_csv << ',' << s.vertical_p2p << '\n';
    writePose(p);
    bag->writeStep(s, p, runner->odometry(), runner->filter(), false);
    if (next_snapshot <= 2 && t_end > t_begin &&
        s.t >= t_begin + next_snapshot * (t_end - t_begin) / 3.0) {
      snapshot();
      ++next_snapshot;
    }
  };
  const bool tty = isatty(STDERR_FILENO);
  int last_percent = -1;
  auto progress = [&](double f) {
    if (!tty) return;
    const int pc = static_cast<int>(100.0 * f);
    if (pc == last_percent) return;
    last_percent = pc;
    const int bar = pc * 40 / 100;
    std::fprintf(stderr, "\rpdr_offline [%.*s%*s] %3d %%", bar,
                 "========================================", 40 - bar, "", pc);
  };
  auto feed = [&](const pdr_fusion::ImuSample& s, const sensor_msgs::Imu* msg) {
    if (first) {
      offline::OfflinePose p0 = runner->pose();
      p0.t = s.t;
      writePose(p0);
      bag->setFirstTime(s.t);
      if (map) bag->writeMap(*map, s.t);
      first = false;
    }
    if (bag->enabled()) bag->writeImu(msg ? *msg : toImuMsg(s, bag->stampOf(s.t)));
    runner->addSample(s);
  };

  std::size_t n = 0;
  try {
    if (format != "bag") {
      const pdr_driver::ReadResult r = format == "csv"
                                           ? pdr_driver::readImuCsv(input, csv_options)
                                           : pdr_driver::readIndoorLocationTrace(input, nullptr);
      if (!r.ok) throw std::runtime_error(r.error);
      for (const auto& note : r.notes) std::fprintf(stderr, "pdr_offline: %s\n", note.c_str());
      if (!r.samples.empty()) {
        t_begin = r.samples.front().t;
        t_end = r.samples.back().t;
      }
      for (const pdr_driver::ImuSample& x : r.samples) {
        pdr_fusion::ImuSample s;
        s.t = x.t;
        s.accel = x.accel;
        if (x.has_gyro) s.gyro = x.gyro;
        if (x.has_mag && use_mag) s.mag = x.mag;
        feed(s, nullptr);
        if (++n % 1000 == 0) progress(static_cast<double>(n) / r.samples.size());
      }
    } else {
      rosbag::Bag in;
      try {
        in.open(input, rosbag::bagmode::Read);
      } catch (const rosbag::BagException& e) {
        throw std::runtime_error(input + ": " + e.what());
      }
      std::vector<std::string> topics{imu_topic};
      if (use_mag) topics.push_back(mag_topic);
      rosbag::View view(in, rosbag::TopicQuery(topics));
      t_begin = view.getBeginTime().toSec();
      t_end = view.getEndTime().toSec();
      const double span = std::max(1e-9, t_end - t_begin);
      std::optional<sensor_msgs::MagneticField> last_mag;
      for (const rosbag::MessageInstance& m : view) {
        if (auto mag = m.instantiate<sensor_msgs::MagneticField>()) {
          last_mag = *mag;
          continue;
        }
        auto imu = m.instantiate<sensor_msgs::Imu>();
        if (!imu) continue;
        // attitude_node::onImu
        pdr_fusion::ImuSample s;
        s.t = imu->header.stamp.toSec();
        s.accel = Eigen::Vector3d(imu->linear_acceleration.x, imu->linear_acceleration.y,
                                  imu->linear_acceleration.z);
        if (imu->angular_velocity_covariance[0] != -1.0)
          s.gyro = Eigen::Vector3d(imu->angular_velocity.x, imu->angular_velocity.y,
                                   imu->angular_velocity.z);
        if (last_mag && std::abs((last_mag->header.stamp - imu->header.stamp).toSec()) <= 0.1)
          s.mag = Eigen::Vector3d(last_mag->magnetic_field.x, last_mag->magnetic_field.y,
                                  last_mag->magnetic_field.z);
        feed(s, imu.get());
        if (++n % 1000 == 0) progress((m.getTime().toSec() - t_begin) / span);
      }
      if (n == 0) throw std::runtime_error(input + ": no sensor_msgs/Imu on " + imu_topic);
    }
  } catch (const std::exception& e) {
    if (tty) std::fputc('\n', stderr);
    std::fprintf(stderr, "pdr_offline: %s\n", e.what());
    return 1;
  }
  runner->finish();  // steps still held at the end of the input
  if (tty) std::fprintf(stderr, "\r%60s\r", "");
  if (!runner->steps().empty()) snapshot();  // the particles at the end
  try {
    bag->finish();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pdr_offline: %s/result.bag: %s\n", out_dir.c_str(), e.what());
    return 1;
  }

  // trajectory.png over the map, or over a blank grid around the paths without one.
  try {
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
    if (!estimate_path.empty()) {
      plot.drawMarker(estimate_path.front(), {0, 120, 0}, 8);
      plot.drawMarker(estimate_path.back(), {220, 20, 60}, 8);
    }
    io::writePng(out_dir + "/trajectory.png", plot.image());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pdr_offline: %s/trajectory.png: %s\n", out_dir.c_str(), e.what());
    return 1;
  }

  const auto& c = runner->attitudeStage().counters();
  const auto& oc = runner->counters();
  const auto& p = runner->pose();
  std::fprintf(stderr,
               "pdr_offline: %zu samples, %llu steps (%llu without a length, dropped), %llu "
               "non-finite skipped, %llu gaps, %llu backward jumps; %s (%.2f, %.2f) -> %s\n",
               n, static_cast<unsigned long long>(oc.steps),
               static_cast<unsigned long long>(oc.steps_without_length),
               static_cast<unsigned long long>(c.non_finite),
               static_cast<unsigned long long>(c.gaps),
               static_cast<unsigned long long>(c.time_backwards),
               runner->hasFilter() ? "filter" : "dead reckoning", p.x, p.y, out_dir.c_str());
  if (runner->filter()) {
    const auto& fs = runner->filter()->stats();
    std::fprintf(stderr,
                 "pdr_offline: filter: %ld resamples, %ld deaths, %ld revivals, %ld global "
                 "injections\n",
                 fs.resamples, fs.deaths, fs.revivals, fs.global_injections);
  }
  if (runner->attitudeStage().forwardAxisDegenerate()) {
    std::fprintf(stderr,
                 "pdr_offline: warning: the forward axis was vertical at start; the walking "
                 "heading is unusable (set --forward-axis)\n");
  }
  return 0;
}
