#include "pdr_localization/ros/particle_filter_ros.h"

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <tf2/buffer_core.h>

#include <algorithm>
#include <boost/make_shared.hpp>
#include <cmath>
#include <vector>

#include "pdr_driver/ros/params.h"
#include "pdr_fusion/ros/building_overrides.h"
#include "pdr_localization/io/map_io.h"
#include "pdr_localization/ros/conversions.h"
#include "pdr_localization/ros/field_range_params.h"
#include "pdr_localization/ros/map_loader_ros.h"

namespace pdr_localization {

using pdr_driver::kInf;
using pdr_driver::param;
using pdr_driver::ParamError;
using pdr_driver::paramInRange;

ParticleFilterNodeConfig ParticleFilterNodeConfig::fromParams(const ros::NodeHandle& p) {
  ParticleFilterNodeConfig c;
  auto& f = c.filter;
  f.max_particles = paramInRange<int>(p, "max_particles", f.max_particles, 1, 10000000);
  f.min_particles = paramInRange<int>(p, "min_particles", f.min_particles, 1, f.max_particles);
  f.resample_ess_ratio = paramInRange(p, "resample_ess_ratio", f.resample_ess_ratio, 1e-9, 1.0);
  f.kld_error = paramInRange(p, "kld_err", f.kld_error, 1e-9, 0.999999);
  f.kld_z = paramInRange(p, "kld_z", f.kld_z, 1e-9, kInf);
  f.kld_bin_xy = paramInRange(p, "kld_bin_xy", f.kld_bin_xy, 1e-6, kInf);
  f.kld_bin_heading = paramInRange(p, "kld_bin_heading", f.kld_bin_heading, 1e-6, kInf);
  f.cluster_cell_size = paramInRange(p, "cluster_cell_size", f.cluster_cell_size, 1e-6, kInf);
  f.initial_scale_sigma = paramInRange(p, "initial_scale_sigma", f.initial_scale_sigma, 0.0, 1.0);
  f.revival_backtrack_steps =
      paramInRange<int>(p, "revival_backtrack_steps", f.revival_backtrack_steps, 0, 1000);
  f.revival_position_sigma =
      paramInRange(p, "revival_position_sigma", f.revival_position_sigma, 1e-6, kInf);
  f.revival_heading_sigma =
      paramInRange(p, "revival_heading_sigma", f.revival_heading_sigma, 1e-6, 2.0 * M_PI);
  f.heading_offset_prior = param<bool>(p, "heading_offset_prior", f.heading_offset_prior);
  f.heading_offset_mean =
      paramInRange(p, "heading_offset_mean", f.heading_offset_mean, -M_PI, M_PI);
  f.heading_offset_sigma =
      paramInRange(p, "heading_offset_sigma", f.heading_offset_sigma, 1e-9, M_PI);
  f.mag_observation = param<bool>(p, "mag_observation", f.mag_observation);
  f.mag_north_yaw = paramInRange(p, "mag_north_yaw", f.mag_north_yaw, -M_PI, M_PI);
  f.mag_sigma = paramInRange(p, "mag_sigma", f.mag_sigma, 1e-9, kInf);
  // ~building_file's start-heading prior and field observation (an explicit parameter that says
  // otherwise is refused there; the reader checked the ranges).
  pdr_fusion::ros_layer::BuildingOverrides building(
      p, pdr_fusion::building::Component::ParticleFilter);
  building.apply("heading_offset_prior", f.heading_offset_prior);
  building.apply("heading_offset_mean", f.heading_offset_mean);
  building.apply("heading_offset_sigma", f.heading_offset_sigma);
  building.apply("mag_observation", f.mag_observation);
  building.apply("mag_north_yaw", f.mag_north_yaw);
  building.apply("mag_sigma", f.mag_sigma);
  building.checkAllApplied();
  auto& m = c.motion;
  m.length_sigma_min = paramInRange(p, "length_sigma_min", m.length_sigma_min, 1e-9, kInf);
  m.heading_sigma_min = paramInRange(p, "heading_sigma_min", m.heading_sigma_min, 1e-9, kInf);
  m.scale_walk_sigma = paramInRange(p, "scale_walk_sigma", m.scale_walk_sigma, 0.0, kInf);
  m.offset_walk_sigma = paramInRange(p, "offset_walk_sigma", m.offset_walk_sigma, 0.0, kInf);
  m.scale_min = paramInRange(p, "scale_min", m.scale_min, 1e-6, kInf);
  m.scale_max = paramInRange(p, "scale_max", m.scale_max, m.scale_min + 1e-9, kInf);
  auto& w = c.walls;
  w.occupied_threshold = paramInRange<int>(p, "occupied_threshold", w.occupied_threshold, 1, 100);
  w.unknown_is_wall = param<bool>(p, "unknown_is_wall", w.unknown_is_wall);
  w.inflation_radius = paramInRange(p, "inflation_radius", w.inflation_radius, 0.0, kInf);
  w.crossing_weight = param<double>(p, "wall_crossing_weight", w.crossing_weight);
  if (!(w.crossing_weight >= 0.0 && w.crossing_weight < 1.0)) {
    throw ParamError("parameter " + p.resolveName("wall_crossing_weight") + " = " +
                     std::to_string(w.crossing_weight) + " is outside [0, 1)");
  }
  w.unknown_depth_sigma = paramInRange(p, "unknown_depth_sigma", w.unknown_depth_sigma, 0.0, kInf);
  c.map_file = param<std::string>(p, "map_file", "");
  c.floor_bounds = readFloorBounds(p);
  c.floor = paramInRange<int>(p, "floor", 0, 0, static_cast<int>(c.floor_bounds.size()) - 2);
  c.flatten_alpha = param<bool>(p, "flatten_alpha", c.flatten_alpha);
  const std::string map_switch =
      param<std::string>(p, "map_switch", mapSwitchModeName(c.map_switch));
  if (!parseMapSwitchMode(map_switch, &c.map_switch)) {
    throw ParamError("parameter " + p.resolveName("map_switch") + " = '" + map_switch +
                     "' is not one of redraw, keep");
  }
  c.global_frame = pdr_driver::frameParam(p, "global_frame_id", c.global_frame);
  c.odom_frame = pdr_driver::frameParam(p, "odom_frame_id", c.odom_frame);
  c.transform_tolerance = paramInRange(p, "transform_tolerance", c.transform_tolerance, 0.0, 10.0);
  c.tf_rate = paramInRange(p, "tf_rate", c.tf_rate, 0.0, 1000.0);
  c.unknown_heading = param<bool>(p, "unknown_heading", c.unknown_heading);
  c.initial_mode = param<std::string>(p, "initial_mode", c.initial_mode);
  if (c.initial_mode != "wait" && c.initial_mode != "pose" && c.initial_mode != "position" &&
      c.initial_mode != "global") {
    throw ParamError("parameter " + p.resolveName("initial_mode") + " = '" + c.initial_mode +
                     "' is not one of wait, pose, position, global");
  }
  c.initial_x = paramInRange(p, "initial_pose_x", c.initial_x, -kInf, kInf);
  c.initial_y = paramInRange(p, "initial_pose_y", c.initial_y, -kInf, kInf);
  c.initial_yaw = paramInRange(p, "initial_pose_a", c.initial_yaw, -kInf, kInf);
  c.initial_cov_xx = paramInRange(p, "initial_cov_xx", c.initial_cov_xx, 0.0, kInf);
  c.initial_cov_yy = paramInRange(p, "initial_cov_yy", c.initial_cov_yy, 0.0, kInf);
  c.initial_cov_aa = paramInRange(p, "initial_cov_aa", c.initial_cov_aa, 0.0, kInf);
  c.seed = paramInRange<int>(p, "seed", c.seed, 0, 2147483647);
  c.max_path_length = paramInRange<int>(p, "max_path_length", c.max_path_length, 1, 100000000);
  c.smooth = param<bool>(p, "smooth", c.smooth);
  f.keep_lineage = c.smooth;
  c.smooth_period = paramInRange(p, "smooth_period", c.smooth_period, 0.0, 86400.0);
  c.smooth_idle = paramInRange(p, "smooth_idle", c.smooth_idle, 0.0, 3600.0);
  c.barometer = param<bool>(p, "barometer", c.barometer);
  auto& cl = c.climb;
  readFieldRanges(p, climbRanges(), cl);
  // The cores' own checks (cross-field rules) as a last word.
  for (const std::string& e : {f.validate(), m.validate(), w.validate(), cl.validate()}) {
    if (!e.empty()) throw ParamError("parameter ~" + e);
  }
  return c;
}

ParticleFilterRos::ParticleFilterRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), config_(ParticleFilterNodeConfig::fromParams(pnh)) {
  // One pose per step: a burst of steps (the step node releases a bout's first steps together)
  // must not overflow the outgoing queue of a slow subscriber link and drop poses. The cloud and
  // the path are snapshots; only the newest matters.
  pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("pdr/pose", 100, true);
  cloud_pub_ = nh_.advertise<geometry_msgs::PoseArray>("particlecloud", 2, true);
  path_pub_ = nh_.advertise<nav_msgs::Path>("pdr/path", 2, true);
  path_.header.frame_id = config_.global_frame;
  if (config_.smooth) {
    SmoothedPathConfig sc;
    sc.period = config_.smooth_period;
    sc.idle = config_.smooth_idle;
    sc.max_length = config_.max_path_length;
    sc.frame = config_.global_frame;
    smoothed_ = std::make_unique<SmoothedPathRos>(nh_, sc, [this] { return filter_.get(); });
  }
  updater_ = std::make_unique<pdr_driver::DiagnosticsUpdater>(nh_, pnh_, pnh_.getNamespace());
  updater_->setHardwareID("none");
  updater_->add("particle filter", this, &ParticleFilterRos::diagnose);
  if (!config_.map_file.empty()) {
    setMap(loadMapForRos(config_.map_file, config_.floor_bounds, config_.floor,
                         config_.flatten_alpha));
    floor_sub_ = nh_.subscribe("floor", 1, &ParticleFilterRos::floorCallback, this);
  } else {
    map_sub_ = nh_.subscribe("map", 1, &ParticleFilterRos::mapCallback, this);
  }
  step_sub_ = nh_.subscribe("pdr/steps", 100, &ParticleFilterRos::stepCallback, this);
  if (config_.barometer) {
    climb_ = std::make_unique<ClimbDetector>(config_.climb);
    // floor_tracker's queue: a burst of a second of pressures at 200 Hz.
    pressure_sub_ = nh_.subscribe("imu/pressure", 200, &ParticleFilterRos::pressureCallback, this);
  }
  initialpose_sub_ = nh_.subscribe("initialpose", 2, &ParticleFilterRos::initialPoseCallback, this);
  global_srv_ =
      nh_.advertiseService("global_localization", &ParticleFilterRos::globalLocalization, this);
  if (config_.tf_rate > 0.0) {
    tf_timer_ =
        nh_.createTimer(ros::Duration(1.0 / config_.tf_rate), [this](const ros::TimerEvent&) {
          if (have_transform_) publishTransform(ros::Time::now(), false);
        });
  }
  diag_timer_ =
      nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_->update(); });
}

void ParticleFilterRos::setMap(const OccupancyGrid& grid) {
  auto walls = std::make_shared<WallMap>(grid, config_.walls);
  if (walls->freeCells().empty()) {
    throw io::MapError("the map has no free cell (check occupied_threshold / unknown_is_wall)");
  }
  // A new map (another floor from map_loader) keeps a running estimate (map_switch.h, the one
  // rule pdr_offline --barometer follows too); otherwise the initial mode. ~smooth: a redraw cuts
  // the lineage (the track before is kept, smoothed up to the switch), keep lets it go on.
  const bool cut = smoothed_ && filter_ && filter_->initialized() &&
                   config_.map_switch == MapSwitchMode::kRedraw;
  const std::vector<SmoothedPoint> before =
      cut ? filter_->smoothedTrack() : std::vector<SmoothedPoint>();
  MapSwitchResult r = switchMap(
      std::move(filter_), walls, config_.filter, std::make_shared<StepMotionModel>(config_.motion),
      static_cast<uint64_t>(config_.seed), odom_.heading(), config_.map_switch);
  filter_ = std::move(r.filter);
  walls_ = std::move(walls);
  ROS_INFO("particle_filter: map %d x %d cells at %.3f m, %zu free", grid.width(), grid.height(),
           grid.resolution(), walls_->freeCells().size());
  if (r.carried) {
    const PoseEstimate& e = filter_->estimate();
    ROS_INFO("particle_filter: new map, estimate (%.2f, %.2f) carried over (%s)", e.x, e.y,
             mapSwitchModeName(config_.map_switch));
    publishEstimate(betweenSteps());
    if (cut) smoothed_->redrawn(before);
  } else {
    applyInitialMode(betweenSteps());
  }
}

void ParticleFilterRos::newFilter() {
  filter_ = std::make_unique<ParticleFilter>(
      config_.filter, std::make_shared<StepMotionModel>(config_.motion),
      std::make_shared<WallConstraint>(walls_), RandomEngine(static_cast<uint64_t>(config_.seed)));
}

void ParticleFilterRos::applyInitialMode(const ros::Time& stamp) {
  const double ref = odom_.heading();
  if (config_.initial_mode == "pose") {
    filter_->initGaussian(
        Eigen::Vector3d(config_.initial_x, config_.initial_y, config_.initial_yaw),
        Eigen::Vector3d(config_.initial_cov_xx, config_.initial_cov_yy, config_.initial_cov_aa)
            .asDiagonal(),
        ref);
  } else if (config_.initial_mode == "position") {
    filter_->initKnownPosition(
        Eigen::Vector2d(config_.initial_x, config_.initial_y),
        Eigen::Vector2d(config_.initial_cov_xx, config_.initial_cov_yy).asDiagonal(), ref);
  } else if (config_.initial_mode == "global") {
    filter_->initGlobal(ref);
  }
  if (filter_->initialized()) publishInitialised(stamp);
}

void ParticleFilterRos::mapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  if (map_msg_ && (map_msg_ == msg || *map_msg_ == *msg)) {
    ++duplicate_maps_;
    return;
  }
  try {
    setMap(ros_conv::fromMsg(*msg));
    map_msg_ = msg;
  } catch (const std::exception& e) {
    ROS_ERROR("particle_filter: map rejected: %s", e.what());
  }
}

void ParticleFilterRos::floorCallback(const std_msgs::Int32& msg) {
  if (msg.data == config_.floor) return;
  try {
    setMap(loadMapForRos(config_.map_file, config_.floor_bounds, msg.data, config_.flatten_alpha));
    config_.floor = msg.data;
    ROS_INFO("particle_filter: switched to floor %d", config_.floor);
  } catch (const std::exception& e) {
    ROS_ERROR("particle_filter: cannot switch to floor %d: %s", msg.data, e.what());
  }
}

void ParticleFilterRos::pressureCallback(const sensor_msgs::FluidPressure& msg) {
  climb_->addPressure(msg.header.stamp.toSec(), msg.fluid_pressure);
}

void ParticleFilterRos::stepCallback(const pdr_msgs::Step& msg) {
  if (!steps_refused_.accept(msg)) return;
  const ros::Time stamp = msg.event.header.stamp;
  const bool time_went_back = !last_stamp_.isZero() && stamp < last_stamp_;
  if (time_went_back) {
    ROS_WARN(
        "particle_filter: step stamp went back %.3f s (bag loop?): odometry, path and filter "
        "restarted as at the start (~initial_mode %s)",
        (last_stamp_ - stamp).toSec(), config_.initial_mode.c_str());
    odom_.reset();
    path_.poses.clear();
    have_transform_ = false;
    last_published_ = ros::Time();
    // The tf stamps sent are kept: a listener forgets them when ROS time goes back, not the steps'
    // time, and so does publishTransform.
    ++time_resets_;
    if (filter_) {
      // The walk starts again: a fresh filter (the same seed) from the initial mode, not the old
      // walk's particles carried on. Its start is dated at the step's beginning, before the step.
      newFilter();
      const double period = msg.event.period;
      applyInitialMode(period > 0.0 && stamp.toSec() > period ? stamp - ros::Duration(period)
                                                              : stamp);
    }
  }
  last_stamp_ = stamp;
  const StepInput step = ros_conv::stepFromMsg(msg);
  odom_.update(step.length, step.length_variance, step.heading, step.heading_variance);
  if (!filter_ || !filter_->initialized()) {
    ++steps_ignored_;
    ROS_WARN_THROTTLE(5.0, "particle_filter: %s; %ld steps ignored",
                      filter_ ? "waiting for initialpose or global_localization"
                              : "still waiting for a map on 'map'",
                      steps_ignored_);
    return;
  }
  const long deaths = filter_->stats().deaths;
  filter_->update(climb_ ? climb_->apply(step) : step);
  if (filter_->stats().deaths != deaths) {
    ROS_WARN(
        "particle_filter: every particle died at step %ld (revivals %ld, global injections %ld)",
        filter_->stats().steps, filter_->stats().revivals, filter_->stats().global_injections);
  }
  publishEstimate(stamp);
  if (smoothed_) smoothed_->step(stamp.toSec());
}

void ParticleFilterRos::initialPoseCallback(const geometry_msgs::PoseWithCovarianceStamped& msg) {
  if (!filter_) {
    ++initialpose_rejected_;
    ROS_WARN("particle_filter: initialpose ignored: no map yet");
    return;
  }
  if (!msg.header.frame_id.empty() && msg.header.frame_id != config_.global_frame) {
    ++initialpose_rejected_;
    ROS_ERROR("particle_filter: initialpose in frame '%s' ignored: expected '%s'",
              msg.header.frame_id.c_str(), config_.global_frame.c_str());
    return;
  }
  const auto& p = msg.pose.pose;
  const auto& c = msg.pose.covariance;
  const double yaw = ros_conv::quaternionToYaw(p.orientation);
  if (config_.unknown_heading) {
    Eigen::Matrix2d cov;
    cov << c[0], c[1], c[6], c[7];
    filter_->initKnownPosition(Eigen::Vector2d(p.position.x, p.position.y), cov, odom_.heading());
    ROS_INFO("particle_filter: initialised at (%.2f, %.2f), heading unknown", p.position.x,
             p.position.y);
  } else {
    Eigen::Matrix3d cov;
    cov << c[0], c[1], c[5], c[6], c[7], c[11], c[30], c[31], c[35];
    filter_->initGaussian(Eigen::Vector3d(p.position.x, p.position.y, yaw), cov, odom_.heading());
    ROS_INFO("particle_filter: initialised at (%.2f, %.2f, %.2f rad)", p.position.x, p.position.y,
             yaw);
  }
  path_.poses.clear();
  publishInitialised(msg.header.stamp.isZero() ? ros::Time::now() : msg.header.stamp);
}

bool ParticleFilterRos::globalLocalization(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  if (!filter_) {
    ROS_WARN("particle_filter: global_localization refused: no map yet");
    return false;
  }
  filter_->initGlobal(odom_.heading());
  path_.poses.clear();
  ROS_INFO("particle_filter: global localization, %zu particles", filter_->particles().size());
  publishInitialised(betweenSteps());
  return true;
}

void ParticleFilterRos::publishInitialised(const ros::Time& stamp) {
  publishEstimate(stamp);
  if (smoothed_) smoothed_->restart(stamp.toSec());
}

ros::Time ParticleFilterRos::betweenSteps() const {
  const ros::Time base = last_stamp_.isZero() ? ros::Time::now() : last_stamp_;
  if (last_published_.isZero()) return base;
  return std::max(base, last_published_ + ros::Duration(0, 1));
}

void ParticleFilterRos::publishEstimate(const ros::Time& stamp) {
  last_published_ = std::max(last_published_, stamp);
  const PoseEstimate& e = filter_->estimate();
  // Per step (not per sample): fresh messages, shared with the subscribers instead of copied.
  const auto pose_msg = boost::make_shared<geometry_msgs::PoseWithCovarianceStamped>();
  geometry_msgs::PoseWithCovarianceStamped& pose = *pose_msg;
  pose.header.stamp = stamp;
  pose.header.frame_id = config_.global_frame;
  pose.pose.pose = ros_conv::pose2d(e.x, e.y, e.yaw);
  const int idx[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) pose.pose.covariance[idx[r] * 6 + idx[c]] = e.covariance(r, c);
  }
  pose_pub_.publish(pose_msg);

  const auto cloud_msg = boost::make_shared<geometry_msgs::PoseArray>();
  geometry_msgs::PoseArray& cloud = *cloud_msg;
  cloud.header = pose.header;
  const double ref = filter_->referenceHeading();
  cloud.poses.reserve(filter_->particles().size());
  for (const auto& p : filter_->particles()) {
    cloud.poses.push_back(ros_conv::pose2d(p.x, p.y, ref + p.heading_offset));
  }
  cloud_pub_.publish(cloud_msg);

  geometry_msgs::PoseStamped ps;
  ps.header = pose.header;
  ps.pose = pose.pose.pose;
  path_.header.stamp = stamp;
  path_.poses.push_back(ps);
  if (static_cast<int>(path_.poses.size()) > config_.max_path_length) {
    path_.poses.erase(path_.poses.begin());
  }
  path_pub_.publish(boost::make_shared<nav_msgs::Path>(path_));  // path_ keeps growing

  // map -> odom = map -> base * (odom -> base)^-1, with odom -> base as dead reckoning has it.
  const double dyaw = e.yaw - odom_.heading();
  const double c = std::cos(dyaw), s = std::sin(dyaw);
  map_odom_yaw_ = dyaw;
  map_odom_x_ = e.x - (c * odom_.x() - s * odom_.y());
  map_odom_y_ = e.y - (s * odom_.x() + c * odom_.y());
  have_transform_ = true;
  publishTransform(stamp, true);
}

void ParticleFilterRos::publishTransform(const ros::Time& stamp, bool at_stamp) {
  // ROS time going back (a bag looping with use_sim_time): a tf2_ros::TransformListener on this
  // clock clears its buffer at its first /tf message after the jump, so the stamps sent before
  // are nobody's any more.
  const ros::Time now = ros::Time::now();
  if (now < last_now_) {
    tf_stamps_.clear();
    ++tf_clock_resets_;
  }
  last_now_ = now;
  // The timer again at a date it sent (it fires twice after the clock jumped forward): nothing
  // new, the newest stamp sent carries this estimate already.
  if (!at_stamp && tf_stamps_.count(stamp + ros::Duration(config_.transform_tolerance)) > 0) return;
  geometry_msgs::TransformStamped t;
  t.header.frame_id = config_.global_frame;
  t.child_frame_id = config_.odom_frame;
  t.transform.translation.x = map_odom_x_;
  t.transform.translation.y = map_odom_y_;
  t.transform.rotation = ros_conv::yawToQuaternion(map_odom_yaw_);
  // One message: its dates reach a listener together.
  std::vector<geometry_msgs::TransformStamped> out;
  const ros::Duration cache(tf2::BufferCore::DEFAULT_CACHE_TIME);
  const auto add = [&](const ros::Time& at) {
    if (!tf_stamps_.empty() && at + cache < *tf_stamps_.rbegin()) {
      ++tf_stamps_too_old_;  // a listener would drop it (TF_OLD_DATA): after a long stand
      return;
    }
    if (!tf_stamps_.insert(at).second) {
      ++tf_stamps_refused_;
      ROS_WARN_THROTTLE(10.0,
                        "particle_filter: %s -> %s at %.9f not sent: that stamp was sent already",
                        t.header.frame_id.c_str(), t.child_frame_id.c_str(), at.toSec());
      return;
    }
    t.header.stamp = at;
    out.push_back(t);
  };
  if (at_stamp && config_.transform_tolerance > 0.0) add(stamp);
  add(stamp + ros::Duration(config_.transform_tolerance));
  // The newest map -> odom always carries the newest estimate, so that a lookup at ros::Time(0)
  // gets it: when a later stamp was sent (the tf timer dated the old estimate now +
  // transform_tolerance, after the last step), this one goes 1 ns after that too.
  if (out.empty() || out.back().header.stamp != *tf_stamps_.rbegin()) {
    add(*tf_stamps_.rbegin() + ros::Duration(0, 1));
  }
  // Stamps more than a buffer's cache time before the newest: a listener drops them as old anyway.
  while (*tf_stamps_.begin() + cache < *tf_stamps_.rbegin()) tf_stamps_.erase(tf_stamps_.begin());
  if (!out.empty()) tf_.sendTransform(out);
}

void ParticleFilterRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  if (!filter_) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "still waiting for a map on 'map'");
  } else if (!filter_->initialized()) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                 "waiting for initialpose or global_localization");
  } else if (filter_->stats().steps == 0) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK,
                 "initialised, still waiting for data on pdr/steps");
  } else {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "tracking");
  }
  if (filter_) {
    const FilterStats& s = filter_->stats();
    stat.add("particles", filter_->particles().size());
    stat.add("effective sample size", s.ess);
    stat.add("spread [m]", s.spread);
    stat.add("steps", s.steps);
    stat.add("resamples", s.resamples);
    stat.add("deaths", s.deaths);
    stat.add("revivals", s.revivals);
    stat.add("global injections", s.global_injections);
    stat.add("main cluster weight", filter_->estimate().cluster_weight);
  }
  if (smoothed_) smoothed_->diagnose(stat);
  if (!config_.map_file.empty()) stat.add("floor", config_.floor);  // following `floor`
  if (climb_) {
    const ClimbCounters& c = climb_->counters();
    stat.add("pressures", c.pressures);
    stat.add("pressures rejected", c.rejected);
    stat.add("steps climbing (length sigma widened)", c.climbing_steps);
    stat.add("steps without pressures to tell", c.steps_no_rate);
  }
  stat.add("steps ignored", steps_ignored_);
  stat.add("steps refused (not finite, negative length)", steps_refused_.count());
  stat.add("initialpose rejected", initialpose_rejected_);
  stat.add("time resets", time_resets_);
  stat.add("tf stamps sent already (not sent again)", tf_stamps_refused_);
  stat.add("tf stamps older than a listener keeps (not sent)", tf_stamps_too_old_);
  stat.add("tf stamps forgotten: ROS time went back", tf_clock_resets_);
  stat.add("same map received again (ignored)", duplicate_maps_);
}

}  // namespace pdr_localization
