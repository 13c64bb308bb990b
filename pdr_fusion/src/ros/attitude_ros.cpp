#include "pdr_fusion/ros/attitude_ros.h"

#include <pdr_msgs/ImuCalibration.h>
#include <std_msgs/Float64.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "pdr_driver/ros/params.h"
#include "pdr_fusion/ros/imu_sample_msg.h"

namespace pdr_fusion {
namespace ros_layer {

namespace {
// Yaw variance reported when the yaw is not observable (no gyroscope).
constexpr double kUnknownYawVariance = 1e6;
// Stamps further than this from ROS time [s] (a tf buffer's cache): what is dated by them (the
// steps, tf's map -> odom and odom -> base_link) is of no use to a listener on this clock.
constexpr double kStampClockLimit = 10.0;

// Why the stamps and ROS time disagree, in the words of the usual causes.
std::string clockAdvice(double offset) {
  char head[160];
  std::snprintf(head, sizeof head, "imu/data_raw is stamped %.0f s %s ROS time", std::abs(offset),
                offset < 0.0 ? "behind" : "ahead of");
  if (!ros::Time::isSimTime())
    return std::string(head) +
           " (wall clock): a recording played without simulated time? Replay with "
           "launch/replay.launch, or `rosbag play --clock` with /use_sim_time true set before "
           "the nodes start";
  if (ros::Time::now().isZero())
    return std::string(head) + " (use_sim_time is set, no /clock yet): start `rosbag play --clock`";
  return std::string(head) +
         " (simulated time from /clock): is /clock published by the player of this recording?";
}

// The node's last words. A node stopped by SIGINT is destroyed after ros::spin() returned, when
// roscpp and rosconsole are shut down already and ROS_INFO / ROS_ERROR print nothing: the
// message then goes to stdout / stderr directly.
void logAtEnd(bool error, const std::string& message) {
  if (ros::ok()) {
    if (error) {
      ROS_ERROR("attitude_node: %s", message.c_str());
    } else {
      ROS_INFO("attitude_node: %s", message.c_str());
    }
    return;
  }
  std::fprintf(error ? stderr : stdout, "[%s] attitude_node: %s\n", error ? "ERROR" : " INFO",
               message.c_str());
}
}  // namespace

AttitudeRos::AttitudeRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh),
      pnh_(pnh),
      config_(loadPipelineConfig(pnh, &calibration_source_, &mag_offset_source_)),
      updater_(nh, pnh, pnh.getNamespace()) {
  if (!mag_offset_source_.store.empty() && config_.heading.mag_hard_iron == MagHardIron::Running) {
    store_ = std::make_unique<calibration::MagOffsetStore>(mag_offset_source_.store,
                                                           mag_offset_source_.store_interval,
                                                           "attitude_node " + pnh.getNamespace());
  }
  for (const std::string& section : calibration_source_.missing_sections) {
    ROS_WARN("attitude_node: %s has no %s section: that triad is used uncalibrated",
             calibration_source_.source.c_str(), section.c_str());
  }
  pipeline_ = std::make_unique<FusionPipeline>(config_);
  using pdr_driver::Interval;
  using pdr_driver::kInf;
  using pdr_driver::paramInRange;
  min_freq_ = paramInRange(pnh_, "expected_rate_min", min_freq_, 0.0, kInf, Interval::LowOpen);
  max_freq_ = paramInRange(pnh_, "expected_rate_max", max_freq_, min_freq_, kInf);
  updater_.setHardwareID(pdr_driver::param<std::string>(pnh_, "hardware_id", "imu"));
  imu_pub_ = std::make_unique<diagnostic_updater::DiagnosedPublisher<sensor_msgs::Imu>>(
      nh_.advertise<sensor_msgs::Imu>("imu/data", 50), updater_,
      diagnostic_updater::FrequencyStatusParam(&min_freq_, &max_freq_, 0.1, 10),
      diagnostic_updater::TimeStampStatusParam(-1.0, 1.0));
  // The rate window starts with the first data and restarts when time went back (a bag that
  // loops) instead of spanning the jump.
  updater_.onWindowRestart([this] { imu_pub_->clear_window(); });
  heading_pub_ = nh_.advertise<std_msgs::Float64>("imu/heading", 50);
  calibration_pub_ = nh_.advertise<pdr_msgs::ImuCalibration>("imu/calibration", 1, true);
  publishCalibration();
  updater_.add("attitude", this, &AttitudeRos::diagnose);
  imu_sub_ = nh_.subscribe("imu/data_raw", 200, &ImuMagSync::addImu, &sync_);
  if (config_.heading.use_magnetometer) {
    mag_sub_ = nh_.subscribe("imu/mag", 200, &ImuMagSync::addMag, &sync_);
  }
  waiting_timer_ = nh_.createWallTimer(ros::WallDuration(5.0), &AttitudeRos::waitingCheck, this);
}

AttitudeRos::~AttitudeRos() {
  if (!store_) return;
  const auto estimate = runningEstimate();
  std::string error;
  if (!estimate) {
    logAtEnd(false, store_->path() + " not written: the running hard-iron estimate is not known");
  } else if (store_->write(*estimate, &error)) {
    char what[96];
    std::snprintf(what, sizeof what, "the running hard-iron estimate (%.2f, %.2f, %.2f) uT",
                  estimate->x() * 1e6, estimate->y() * 1e6, estimate->z() * 1e6);
    logAtEnd(false, std::string(what) + " written to " + store_->path());
  } else {
    logAtEnd(true, "the hard-iron offset store: " + error);
  }
}

std::optional<Eigen::Vector3d> AttitudeRos::runningEstimate() const {
  if (config_.heading.mag_hard_iron != MagHardIron::Running || !pipeline_->hardIron().known())
    return std::nullopt;
  return pipeline_->hardIron().offset();
}

std::string AttitudeRos::offsetInUse() const {
  const auto show = [](const Eigen::Vector3d& h, const std::string& from) {
    char v[96];
    std::snprintf(v, sizeof v, "%.2f %.2f %.2f", h.x() * 1e6, h.y() * 1e6, h.z() * 1e6);
    return std::string(v) + " (" + from + ")";
  };
  const MagOffsetSource& src = mag_offset_source_;
  if (config_.heading.mag_hard_iron == MagHardIron::Running) {
    const std::string started = src.from == "none" ? "" : ", started from " + src.from;
    if (const auto estimate = runningEstimate())
      return show(*estimate, "running estimate" + started);
    return "not known yet (running estimate" + started + ")";
  }
  if (config_.heading.mag_offset) return show(*config_.heading.mag_offset, src.from);
  return "none";
}

void AttitudeRos::publishCalibration() {
  pdr_msgs::ImuCalibration m;
  m.header.stamp = ros::Time::now();
  m.source = calibration_source_.source;
  for (const std::string& section : calibration_source_.missing_sections) {
    m.source += " (no " + section + " section)";
  }
  const auto copy = [](const Eigen::Vector3d& v, boost::array<double, 3>& out) {
    for (int k = 0; k < 3; ++k) out[k] = v[k];
  };
  copy(config_.accel_calibration.scale, m.accel_scale);
  copy(config_.accel_calibration.bias, m.accel_bias);
  copy(config_.accel_calibration.nonorthogonality, m.accel_nonorthogonality);
  copy(config_.gyro_calibration.scale, m.gyro_scale);
  copy(config_.gyro_calibration.bias, m.gyro_bias);
  copy(config_.gyro_calibration.nonorthogonality, m.gyro_nonorthogonality);
  copy(config_.gyro_frame_rotation, m.gyro_frame_rotation);
  calibration_pub_.publish(m);
}

void AttitudeRos::waitingCheck(const ros::WallTimerEvent&) {
  if (received_ == 0) {
    ROS_WARN_THROTTLE(30, "attitude_node: still waiting for data on %s",
                      imu_sub_.getTopic().c_str());
  }
}

void AttitudeRos::onImu(const sensor_msgs::Imu::ConstPtr& msg,
                        const std::optional<Eigen::Vector3d>& mag) {
  ++received_;
  const double offset = (msg->header.stamp - ros::Time::now()).toSec();
  if (std::abs(offset) > kStampClockLimit) {
    ++off_clock_;
    ROS_WARN_THROTTLE(30.0, "attitude_node: %s (%lu of %lu samples so far)",
                      clockAdvice(offset).c_str(), static_cast<unsigned long>(off_clock_),
                      static_cast<unsigned long>(received_));
  }
  ImuSample s = ros_layer::toImuSample(*msg);
  if (s.gyro) {
    any_gyro_ = true;
  } else {
    ++no_gyro_;
  }
  s.mag = mag;
  const auto out = pipeline_->process(s);
  std::string error;
  if (store_ && out && !store_->update(out->t, runningEstimate(), &error))
    ROS_ERROR("attitude_node: the hard-iron offset store: %s", error.c_str());
  updater_.update();
  if (!out || !out->initialised) return;

  const sensor_msgs::Imu::Ptr out_msg = imu_pool_.acquire();
  sensor_msgs::Imu& imu = *out_msg;
  imu.header = msg->header;
  imu.orientation.w = out->orientation.w();
  imu.orientation.x = out->orientation.x();
  imu.orientation.y = out->orientation.y();
  imu.orientation.z = out->orientation.z();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      imu.orientation_covariance[3 * r + c] = out->orientation_covariance(r, c);
  }
  if (!out->heading_valid) imu.orientation_covariance[8] = kUnknownYawVariance;
  imu.angular_velocity.x = out->gyro.x();
  imu.angular_velocity.y = out->gyro.y();
  imu.angular_velocity.z = out->gyro.z();
  imu.angular_velocity_covariance = msg->angular_velocity_covariance;
  imu.linear_acceleration.x = out->accel.x();
  imu.linear_acceleration.y = out->accel.y();
  imu.linear_acceleration.z = out->accel.z();
  imu.linear_acceleration_covariance = msg->linear_acceleration_covariance;
  imu_pub_->publish(out_msg);
  if (out->heading_valid && heading_pub_.getNumSubscribers() > 0) {
    const std_msgs::Float64::Ptr h = heading_pool_.acquire();
    h->data = out->walkingHeading();
    heading_pub_.publish(h);
  }
}

void AttitudeRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const PipelineCounters& c = pipeline_->counters();
  using diagnostic_msgs::DiagnosticStatus;
  if (received_ == 0) {
    stat.summary(DiagnosticStatus::WARN, "no data on imu/data_raw yet");
  } else if (!pipeline_->attitude().initialised()) {
    stat.summary(DiagnosticStatus::WARN, "waiting for still samples to initialise the tilt");
  } else if (pipeline_->forwardAxisDegenerate()) {
    stat.summary(DiagnosticStatus::ERROR,
                 "forward_axis was vertical at start: walking heading unusable");
  } else if (pipeline_->forwardAxisMismatched()) {
    stat.summary(DiagnosticStatus::WARN, pipeline_->forwardAxisWarning() +
                                             ": is the sensor mounted as configured? "
                                             "(forward_axis: auto uses the estimate)");
  } else if (!any_gyro_) {
    stat.summary(DiagnosticStatus::WARN, "no gyroscope in the input: heading unavailable");
  } else {
    stat.summary(DiagnosticStatus::OK, "tracking");
  }
  stat.add("calibration", calibration_source_.source);
  stat.add("magnetometer hard-iron offset [uT]", offsetInUse());
  if (!mag_offset_source_.store.empty()) {
    stat.add("magnetometer offset store",
             mag_offset_source_.store +
                 (store_ ? " (written " + std::to_string(store_->writes()) + " times)"
                         : " (read only: heading/mag_hard_iron is not running)"));
  }
  stat.add("samples received", received_);
  stat.add("samples used", c.samples);
  stat.add("non-finite samples skipped", c.non_finite);
  stat.add("non-finite magnetometer samples", c.non_finite_mag);
  stat.add("duplicate stamps", c.zero_dt);
  stat.add("gaps (integrators reset)", c.gaps);
  stat.add("time jumps backwards (filters reset)", c.time_backwards);
  stat.add("samples without gyroscope", no_gyro_);
  stat.add("samples stamped more than " + std::to_string(static_cast<int>(kStampClockLimit)) +
               " s from ROS time",
           off_clock_);
  stat.add("initialised while moving", pipeline_->attitude().initialisedWhileMoving());
  stat.add("accelerometer weight", pipeline_->attitude().accelWeight());
  const Eigen::Vector3d b = pipeline_->heading().gyroBias();
  stat.addf("gyro bias [rad/s]", "%.5f %.5f %.5f", b.x(), b.y(), b.z());
  stat.add("gyro bias learning", pipeline_->heading().learning());
  stat.add("yaw standard deviation [rad]", std::sqrt(pipeline_->heading().yawVariance()));
  stat.add("magnetometer accepted", pipeline_->heading().magAccepted());
  stat.add("magnetometer rejected (disturbed)", pipeline_->heading().magRejected());
  stat.add("steps (gating bias learning)", c.steps);
  stat.add("forward axis from the walk", pipeline_->forwardAxisState());
  stat.add("message pool misses", imu_pool_.misses() + heading_pool_.misses());
}

}  // namespace ros_layer
}  // namespace pdr_fusion
