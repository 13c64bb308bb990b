#include "pdr_localization/offline/offline_runner.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pdr_localization {
namespace offline {

namespace {
// attitude_node: the yaw variance it reports when the yaw is not observable (no gyroscope).
constexpr double kUnknownYawVariance = 1e6;
// step_node: frequency of one step from its period, timed to one sample (10 ms at 100 Hz), and a
// 10 % strength uncertainty (pdr_fusion's toMsg).
constexpr double kPeriodResolution = 0.01;
constexpr double kRelativeStrengthSigma = 0.1;
}  // namespace

double rosTimeRound(double t) {
  // ros::Time::fromSec then toSec.
  std::int64_t sec = static_cast<std::int64_t>(std::floor(t));
  std::int64_t nsec = static_cast<std::int64_t>(std::llround((t - static_cast<double>(sec)) * 1e9));
  sec += nsec / 1000000000;
  nsec %= 1000000000;
  return static_cast<double>(static_cast<std::uint32_t>(sec)) +
         1e-9 * static_cast<double>(static_cast<std::uint32_t>(nsec));
}

OfflineRunner::OfflineRunner(const OfflineConfig& config, std::shared_ptr<const OccupancyGrid> map)
    : config_(config),
      attitude_(config.pipeline),
      step_stage_(config.pipeline),
      length_(pdr_fuzzy::makeStepLengthEstimator(config.step_length)) {
  if (!(config.heading_invalid_variance > 0.0)) {
    std::ostringstream msg;  // params.h's wording for a core's field
    msg << "heading_invalid_variance = " << config.heading_invalid_variance
        << " is outside (0, inf)";
    throw std::invalid_argument(msg.str());
  }
  pose_.x = config.initial.x;
  pose_.y = config.initial.y;
  pose_.yaw = config.initial.has_yaw ? config.initial.yaw : 0.0;
  pose_.floor = config.floor;
  if (config.floor_tracker) {
    if (!map || !config.floor_map) {
      throw std::invalid_argument("floors from a barometer need a map of every floor");
    }
    floor_tracker_ = std::make_unique<FloorTracker>(*config.floor_tracker);
    climb_ = std::make_unique<ClimbDetector>(config.climb);
    pose_.floor = floor_tracker_->floor();
  }
  if (!map) return;
  auto walls = std::make_shared<WallMap>(*map, config.walls);
  if (walls->freeCells().empty()) {
    throw std::invalid_argument(
        "the map has no free cell (check occupied_threshold / unknown_is_wall)");
  }
  filter_ = std::make_unique<ParticleFilter>(
      config.filter, std::make_shared<StepMotionModel>(config.motion),
      std::make_shared<WallConstraint>(walls), RandomEngine(config.seed));
  // particle_filter's initial_mode pose / position / global, before any step (reference 0).
  const InitialPose& ip = config.initial;
  const double ref = odom_.heading();
  if (ip.has_position && ip.has_yaw) {
    filter_->initGaussian(Eigen::Vector3d(ip.x, ip.y, ip.yaw),
                          Eigen::Vector3d(ip.cov_xx, ip.cov_yy, ip.cov_aa).asDiagonal(), ref);
  } else if (ip.has_position) {
    filter_->initKnownPosition(Eigen::Vector2d(ip.x, ip.y),
                               Eigen::Vector2d(ip.cov_xx, ip.cov_yy).asDiagonal(), ref);
  } else {
    filter_->initGlobal(ref);
  }
  takeEstimate();
  stamps_.start(filter_->stats().steps, 0.0,
                pose_.floor);  // dated by the first sample when it comes
}

Eigen::Vector2d OfflineRunner::deadReckoningInMap() const {
  const double a = config_.initial.has_yaw ? config_.initial.yaw : 0.0;
  const double c = std::cos(a), s = std::sin(a);
  return Eigen::Vector2d(config_.initial.x + c * odom_.x() - s * odom_.y(),
                         config_.initial.y + s * odom_.x() + c * odom_.y());
}

void OfflineRunner::addSample(const pdr_fusion::ImuSample& raw) {
  if (counters_.samples == 0 && filter_) stamps_.start(filter_->stats().steps, raw.t, pose_.floor);
  ++counters_.samples;
  // attitude_node::onImu
  const auto out = attitude_.process(raw);
  if (!out || !out->initialised) return;
  ++counters_.oriented_samples;
  if (on_oriented) on_oriented(*out);
  // The imu/data message -> step_node::onImu.
  pdr_fusion::OrientedSample s;
  s.t = raw.t;
  s.accel = out->accel;
  s.has_gyro = raw.gyro.has_value();  // the raw message's angular_velocity_covariance is copied
  s.gyro = s.has_gyro ? out->gyro : Eigen::Vector3d::Zero().eval();
  s.orientation = out->orientation;
  s.yaw_variance = out->heading_valid ? out->orientation_covariance(2, 2) : kUnknownYawVariance;
  s.heading_valid = s.yaw_variance < config_.heading_invalid_variance;
  s.mag = raw.mag;  // imu/mag beside imu/data (step_node takes the field of the same sample)
  const auto stepped = step_stage_.processOriented(s);
  if (!stepped) return;
  for (const pdr_fusion::StepEvent& e : stepped->steps) onStepEvent(e);
}

std::vector<StampedPose2d> OfflineRunner::smoothedPoses() const {
  if (!filter_ || !config_.filter.keep_lineage) return {};
  return stamps_.date(filter_->smoothedTrack());
}

void OfflineRunner::addPressure(double t, double pressure) {
  if (!floor_tracker_) throw std::logic_error("OfflineRunner::addPressure: no floor tracker");
  ++counters_.pressures;
  floor_tracker_->update(t, pressure);  // bad samples are counted by the tracker, as live
  climb_->addPressure(t, pressure);
  const int floor = floor_tracker_->floor();
  if (floor == pose_.floor) return;
  // floor_tracker publishes the new floor; particle_filter's floor callback loads its slice and
  // carries the running estimate over (ParticleFilterRos::setMap).
  std::shared_ptr<const OccupancyGrid> grid = config_.floor_map(floor);
  auto walls = std::make_shared<WallMap>(*grid, config_.walls);
  // --smooth: a redraw cuts the lineage (StepStamps::redrawn); keep lets it go on.
  const bool cut = config_.filter.keep_lineage && config_.map_switch == MapSwitchMode::kRedraw;
  const std::vector<SmoothedPoint> before =
      cut ? filter_->smoothedTrack() : std::vector<SmoothedPoint>();
  MapSwitchResult r = switchMap(std::move(filter_), walls, config_.filter,
                                std::make_shared<StepMotionModel>(config_.motion), config_.seed,
                                odom_.heading(), config_.map_switch);
  filter_ = std::move(r.filter);
  if (cut) stamps_.redrawn(before, filter_->stats().steps);
  takeEstimate();
  pose_.floor = floor;
  ++counters_.floor_changes;
  if (on_floor) on_floor(t, floor, *grid);
}

void OfflineRunner::takeEstimate() {
  const PoseEstimate& e = filter_->estimate();
  pose_.x = e.x;
  pose_.y = e.y;
  pose_.yaw = e.yaw;
  pose_.covariance = e.covariance;
}

void OfflineRunner::finish() {
  for (const pdr_fusion::StepEvent& e : step_stage_.finish()) onStepEvent(e);
}

void OfflineRunner::onStepEvent(const pdr_fusion::StepEvent& e) {
  ++counters_.step_events;
  // pdr_msgs/StepEvent as step_node fills it.
  OfflineStep st;
  st.t = rosTimeRound(e.t);
  st.index = static_cast<std::uint32_t>(e.index);
  st.period = e.period;
  st.frequency = e.frequency;
  st.frequency_variance = std::pow(kPeriodResolution / (e.period * e.period), 2);
  st.strength = e.strength;
  st.strength_variance = std::pow(kRelativeStrengthSigma * e.strength, 2);
  st.vertical_p2p = e.vertical_p2p;
  st.heading = e.heading;
  st.heading_variance = e.heading_variance;
  st.heading_valid = e.heading_valid;
  st.field_yaw = e.field_yaw;
  // step_length_node::onStepEvent
  pdr_fuzzy::StepFeatures f;
  f.frequency = st.frequency;
  f.strength = st.strength;
  f.vertical_p2p = st.vertical_p2p;
  f.period = st.period;
  f.frequency_variance = st.frequency_variance;
  f.strength_variance = st.strength_variance;
  const pdr_fuzzy::StepLengthEstimate est = length_->estimate(f);
  if (!est.valid) {
    ++counters_.steps_without_length;
    return;
  }
  st.length = est.length;
  st.length_variance = est.variance;
  ++counters_.steps;
  const StepInput in = st.filterInput();
  odom_.update(in.length, in.length_variance, in.heading, in.heading_variance);
  pose_.t = st.t;
  if (filter_) {
    filter_->update(climb_ ? climb_->apply(in) : in);
    stamps_.add(st.t, pose_.floor);
    takeEstimate();
  } else {
    const double a = config_.initial.has_yaw ? config_.initial.yaw : 0.0;
    const Eigen::Vector2d p = deadReckoningInMap();
    pose_.x = p.x();
    pose_.y = p.y();
    pose_.yaw = wrapAngle(odom_.heading() + a);
    const Eigen::Matrix2d r = Eigen::Rotation2Dd(a).toRotationMatrix();
    pose_.covariance.setZero();
    pose_.covariance.topLeftCorner<2, 2>() = r * odom_.covariance() * r.transpose();
    pose_.covariance(2, 2) = in.heading_variance;
  }
  steps_.push_back(st);
  if (on_step) on_step(st, pose_);
}

}  // namespace offline
}  // namespace pdr_localization
