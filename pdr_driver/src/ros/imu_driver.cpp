#include "pdr_driver/ros/imu_driver.h"

#include <pdr_msgs/StepEvent.h>

#include <algorithm>
#include <boost/make_shared.hpp>
#include <variant>

#include "pdr_driver/decimal_number.h"
#include "pdr_driver/ros/params.h"
#include "pdr_driver/witmotion_commands.h"

namespace pdr_driver {
namespace {
constexpr double kMinStampStep = 1e-6;  // [s]
constexpr double kGapPeriods = 3.0;     // a time gap is more than this many expected periods

double nowSec() { return ros::Time::now().toSec(); }

}  // namespace

DriverConfig readDriverConfig(const ros::NodeHandle& pnh) {
  DriverConfig c;
  c.port = param(pnh, "port", c.port);
  c.protocol = param(pnh, "protocol", c.protocol);
  c.frame_id = param(pnh, "frame_id", c.frame_id);
  c.witmotion_variant = param(pnh, "witmotion_variant", c.witmotion_variant);
  c.accel_range_g = param(pnh, "accel_range_g", c.accel_range_g);
  c.gyro_range_dps = param(pnh, "gyro_range_dps", c.gyro_range_dps);
  // The numeric ranges with params.h's check and wording ("parameter /imu_driver/timeout = -1
  // is outside (0, 60]"); validateConfig checks the same table again.
  for (const DriverRange& r : driverRanges()) {
    c.*r.field = paramInRange(pnh, r.name, c.*r.field, r.lo_field ? c.*r.lo_field : r.lo, r.hi,
                              r.lo_open ? Interval::LowOpen : Interval::Closed);
  }
  c.expected_rate_set = pnh.hasParam("expected_rate");
  c.witmotion_rate = param(pnh, "witmotion_rate", c.witmotion_rate);
  c.witmotion_save = param(pnh, "witmotion_save", c.witmotion_save);
  c.csv_columns = param(pnh, "csv_columns", c.csv_columns);
  c.csv_delimiter = param(pnh, "csv_delimiter", c.csv_delimiter);
  c.csv_time_unit = param(pnh, "csv_time_unit", c.csv_time_unit);
  c.csv_accel_unit = param(pnh, "csv_accel_unit", c.csv_accel_unit);
  c.csv_gyro_unit = param(pnh, "csv_gyro_unit", c.csv_gyro_unit);
  c.csv_mag_unit = param(pnh, "csv_mag_unit", c.csv_mag_unit);
  c.csv_pressure_unit = param(pnh, "csv_pressure_unit", c.csv_pressure_unit);
  return c;
}

ImuDriver::ImuDriver(ros::NodeHandle nh, ros::NodeHandle pnh, const DriverConfig& config)
    : config_(config),
      updater_(nh, pnh, pnh.getNamespace()),
      transport_(makeTransport(config.port_spec)),
      parser_(makeParser(config)),
      byte_stamper_(1.0 / config.expected_rate, witmotionStreamRates()),
      burst_(1.0 / config.expected_rate),
      backoff_(config.reconnect_min_delay, config.reconnect_max_delay) {
  imu_pub_ = nh.advertise<sensor_msgs::Imu>("imu/data_raw", 200);
  mag_pub_ = nh.advertise<sensor_msgs::MagneticField>("imu/mag", 200);
  pressure_pub_ = nh.advertise<sensor_msgs::FluidPressure>("imu/pressure", 200);
  step_pub_ = nh.advertise<pdr_msgs::StepEvent>("pdr/step_events", 50);
  updater_.setHardwareID(config_.port_spec.describe());
  updater_.add("connection and stream", this, &ImuDriver::diagnose);
  pnh.setParam("diagnostic_period", config_.diagnostic_period);
  if (!config_.witmotion_commands.empty()) module_config_ = "to be sent on connect";
  rate_since_ = nowSec();
}

void ImuDriver::tryConnect(double now) {
  std::string error;
  if (!transport_->open(error)) {
    last_error_ = error;
    const double delay = backoff_.next();
    next_attempt_ = now + delay;
    ROS_WARN_THROTTLE(5.0, "imu_driver: cannot open %s: %s (retrying, next in %.2f s)",
                      config_.port_spec.describe().c_str(), error.c_str(), delay);
    return;
  }
  for (const auto& w : transport_->warnings()) ROS_WARN("imu_driver: %s", w.c_str());
  if (!config_.witmotion_commands.empty()) configureModule();
  parser_->reset();
  burst_.reset();
  byte_stamper_.reset();  // bytes were lost while the link was down
  byte_rate_reported_ = false;
  state_ = LinkState::kConnected;
  last_data_ = nowSec();  // after the module's commands
  ++connects_;
  ROS_INFO("imu_driver: connected to %s (%s protocol)", transport_->describe().c_str(),
           config_.protocol.c_str());
}

void ImuDriver::configureModule() {
  std::string sent, error;
  for (std::size_t i = 0; i < config_.witmotion_commands.size() && error.empty(); ++i) {
    const WitmotionCommand& c = config_.witmotion_commands[i];
    if (i > 0) ros::WallDuration(kWitmotionCommandPause).sleep();
    if (!transport_->write(c.bytes.data(), c.bytes.size(), error)) break;
    sent +=
        (sent.empty() ? "" : ", ") + c.what + " (" + hexBytes(c.bytes.data(), c.bytes.size()) + ")";
  }
  if (error.empty()) {
    ros::WallDuration(kWitmotionCommandPause).sleep();  // the new rate takes a moment
    module_config_ = "sent on connect " + std::to_string(connects_ + 1) + ": " + sent;
    ROS_INFO("imu_driver: wrote to the module: %s", sent.c_str());
  } else {
    module_config_ = "failed on connect " + std::to_string(connects_ + 1) + ": " + error +
                     (sent.empty() ? "" : " (sent before: " + sent + ")");
    ROS_WARN("imu_driver: cannot configure the module: %s", error.c_str());
  }
  config_failed_ = !error.empty();
  // The rate window starts with the module's new rate.
  rate_count_ = 0;
  rate_since_ = nowSec();
}

void ImuDriver::linkLost(const std::string& why, double now) {
  transport_->close();
  state_ = LinkState::kWaiting;
  last_error_ = why;
  ++link_losses_;
  backoff_.reset();
  next_attempt_ = now + backoff_.next();
  ROS_WARN_THROTTLE(5.0, "imu_driver: link to %s lost: %s; reconnecting",
                    config_.port_spec.describe().c_str(), why.c_str());
}

void ImuDriver::spin() { loop(nullptr, true); }

void ImuDriver::run(const std::atomic<bool>& stop) { loop(&stop, false); }

void ImuDriver::loop(const std::atomic<bool>* stop, bool spin_global_queue) {
  std::vector<uint8_t> buf(4096);
  messages_.reserve(64);
  while (ros::ok() && !(stop && stop->load())) {
    const double now = nowSec();
    if (state_ == LinkState::kWaiting) {
      if (now >= next_attempt_) {
        tryConnect(now);
      } else {
        ros::WallDuration(std::min(0.02, next_attempt_ - now)).sleep();
      }
    } else {
      std::string error;
      const long n = transport_->read(buf.data(), buf.size(), 0.02, error);
      const double host = nowSec();
      if (n > 0) {
        last_data_ = host;
        handleBytes(buf.data(), static_cast<std::size_t>(n), host);
      } else if (n < 0) {
        linkLost(error, host);
      } else if (host - last_data_ > config_.timeout) {
        linkLost("no data for " + std::to_string(host - last_data_) + " s (~timeout " +
                     std::to_string(config_.timeout) + " s)",
                 host);
      }
    }
    if (spin_global_queue) ros::spinOnce();
    updater_.update();
  }
  transport_->close();
}

double ImuDriver::stampFor(const ImuSample& s, std::size_t index, std::size_t count,
                           double host_time) {
  double t;
  if (s.has_device_time) {
    t = mapper_.map(s.t, host_time);
  } else if (s.has_stream_offset && byte_stamper_.stamp(s.stream_offset, host_time, t)) {
    if (!byte_rate_reported_) reportByteClockRate();
    if (byte_stamper_.clock().rateChanges() != byte_rate_changes_reported_) reportByteRateChange();
  } else {
    t = burst_.stamp(host_time, index, count);
  }
  if (t <= last_stamp_) t = last_stamp_ + kMinStampStep;  // never backwards, across sources too
  last_stamp_ = t;
  return t;
}

void ImuDriver::reportByteClockRate() {
  byte_rate_reported_ = true;
  const ByteClock& clock = byte_stamper_.clock();
  const double stamped = 1.0 / clock.period();
  if (clock.period() == clock.nominalPeriod()) {
    ROS_INFO(
        "imu_driver: byte clock: the module streams at %.2f Hz; stamped at ~expected_rate "
        "%s Hz (the mapping follows the module's clock)",
        clock.measuredRate(), formatNumber(config_.expected_rate).c_str());
  } else {
    ROS_WARN(
        "imu_driver: the module streams at %.2f Hz, not at ~expected_rate %s Hz: its "
        "samples are stamped at %s Hz; set ~expected_rate to the module's rate, or "
        "~witmotion_rate to set the module's",
        clock.measuredRate(), formatNumber(config_.expected_rate).c_str(),
        formatNumber(stamped).c_str());
  }
}

void ImuDriver::reportByteRateChange() {
  const ByteClock& clock = byte_stamper_.clock();
  byte_rate_changes_reported_ = clock.rateChanges();
  ROS_WARN(
      "imu_driver: byte clock: the module's rate changed while connected: it streams at %.2f Hz "
      "now; its samples are stamped at %s Hz from here (those of the last 2 s, while the "
      "change was measured, kept the old spacing)",
      clock.measuredRate(), formatNumber(1.0 / clock.period()).c_str());
}

double ImuDriver::streamRate() const {
  const ByteClock& clock = byte_stamper_.clock();
  return clock.learned() ? 1.0 / clock.period() : config_.expected_rate;
}

void ImuDriver::handleBytes(const uint8_t* data, std::size_t size, double host_time) {
  std::vector<Message>& msgs = messages_;
  msgs.clear();
  parser_->feed(data, size, msgs);
  std::size_t count = 0;
  for (const auto& m : msgs) count += std::holds_alternative<ImuSample>(m) ? 1 : 0;
  std::size_t index = 0;
  for (const auto& m : msgs) {
    if (const auto* s = std::get_if<ImuSample>(&m)) {
      const double stamp = stampFor(*s, index++, count, host_time);
      if (have_sample_) {
        const double gap = stamp - last_sample_stamp_;
        if (gap > kGapPeriods / streamRate()) {
          ++time_gaps_;
          longest_gap_ = std::max(longest_gap_, gap);
        }
      }
      have_sample_ = true;
      last_sample_stamp_ = stamp;
      publish(*s, stamp);
    } else if (const auto* mag = std::get_if<MagSample>(&m)) {
      // WitMotion sends the field after the rate of the same period: it shares that stamp.
      publishMag(mag->mag, have_sample_ ? last_sample_stamp_ : host_time);
    } else if (const auto* p = std::get_if<PressureSample>(&m)) {
      // 0x56 follows the rate of its period too (ascending type order): the same stamp.
      publishPressure(p->pressure, have_sample_ ? last_sample_stamp_ : host_time);
    } else if (const auto* e = std::get_if<OnboardStep>(&m)) {
      publishStep(*e, e->has_device_time ? std::min(mapper_.convert(e->t), host_time) : host_time);
    } else if (const auto* d = std::get_if<DeviceInfo>(&m)) {
      const std::string desc = d->model + " firmware " + d->firmware + " serial " +
                               std::to_string(d->serial_number) + " rate " +
                               std::to_string(d->sample_rate) + " Hz";
      if (desc != device_) ROS_INFO("imu_driver: device %s", desc.c_str());
      device_ = desc;
    }
  }
}

void ImuDriver::publish(const ImuSample& s, double stamp) {
  const sensor_msgs::Imu::Ptr out = imu_pool_.acquire();
  sensor_msgs::Imu& msg = *out;  // a reused message: every field is written
  msg.header.stamp = ros::Time(stamp);
  msg.header.frame_id = config_.frame_id;
  msg.orientation = geometry_msgs::Quaternion();
  msg.orientation_covariance.fill(0.0);
  msg.orientation_covariance[0] = -1.0;  // no orientation in data_raw (REP-145)
  msg.linear_acceleration.x = s.accel.x();
  msg.linear_acceleration.y = s.accel.y();
  msg.linear_acceleration.z = s.accel.z();
  const double va = config_.linear_acceleration_stddev * config_.linear_acceleration_stddev;
  msg.linear_acceleration_covariance = {va, 0, 0, 0, va, 0, 0, 0, va};
  msg.angular_velocity = geometry_msgs::Vector3();
  msg.angular_velocity_covariance.fill(0.0);
  if (s.has_gyro) {
    msg.angular_velocity.x = s.gyro.x();
    msg.angular_velocity.y = s.gyro.y();
    msg.angular_velocity.z = s.gyro.z();
    const double vw = config_.angular_velocity_stddev * config_.angular_velocity_stddev;
    msg.angular_velocity_covariance = {vw, 0, 0, 0, vw, 0, 0, 0, vw};
  } else {
    msg.angular_velocity_covariance[0] = -1.0;
  }
  imu_pub_.publish(out);
  ++published_;
  ++rate_count_;
  if (s.has_mag) publishMag(s.mag, stamp);
}

void ImuDriver::publishMag(const Eigen::Vector3d& mag, double stamp) {
  const sensor_msgs::MagneticField::Ptr out = mag_pool_.acquire();
  sensor_msgs::MagneticField& msg = *out;
  msg.header.stamp = ros::Time(stamp);
  msg.header.frame_id = config_.frame_id;
  msg.magnetic_field.x = mag.x();
  msg.magnetic_field.y = mag.y();
  msg.magnetic_field.z = mag.z();
  const double v = config_.magnetic_field_stddev * config_.magnetic_field_stddev;
  msg.magnetic_field_covariance = {v, 0, 0, 0, v, 0, 0, 0, v};
  mag_pub_.publish(out);
  ++mags_;
}

void ImuDriver::publishPressure(double pressure, double stamp) {
  const sensor_msgs::FluidPressure::Ptr out = pressure_pool_.acquire();
  sensor_msgs::FluidPressure& msg = *out;
  msg.header.stamp = ros::Time(stamp);
  msg.header.frame_id = config_.frame_id;
  msg.fluid_pressure = pressure;
  msg.variance = config_.fluid_pressure_stddev * config_.fluid_pressure_stddev;
  pressure_pub_.publish(out);
  ++pressures_;
}

void ImuDriver::publishStep(const OnboardStep& e, double stamp) {
  const pdr_msgs::StepEvent::Ptr out = boost::make_shared<pdr_msgs::StepEvent>();  // rare
  pdr_msgs::StepEvent& msg = *out;
  msg.header.stamp = ros::Time(stamp);
  msg.header.frame_id = config_.frame_id;
  msg.index = e.index;
  msg.period = e.period;
  msg.frequency = e.period > 0 ? 1.0 / e.period : 0.0;
  msg.heading = e.heading;
  msg.heading_valid = true;
  msg.length_onboard = e.length;
  step_pub_.publish(out);
  ++steps_;
}

void ImuDriver::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const double now = nowSec();
  const double span = now - rate_since_;
  const double rate = span > 0 ? rate_count_ / span : 0.0;
  rate_count_ = 0;
  rate_since_ = now;
  const ParserCounters& c = parser_->counters();
  const bool connected = state_ == LinkState::kConnected;
  const bool rate_ok =
      std::abs(rate - config_.expected_rate) <= config_.rate_tolerance * config_.expected_rate;
  if (!connected) {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::ERROR, "disconnected: %s",
                  last_error_.c_str());
  } else if (config_failed_) {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "module configuration %s",
                  module_config_.c_str());
  } else if (!rate_ok) {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "rate %.1f Hz, expected %.1f Hz", rate,
                  config_.expected_rate);
  } else {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "streaming at %.1f Hz", rate);
  }
  stat.add("connection state", connected ? "connected" : "waiting");
  stat.add("port", config_.port_spec.describe());
  stat.add("protocol", config_.protocol);
  stat.add("device", device_.empty() ? "unknown" : device_);
  stat.add("module configuration", module_config_);
  stat.addf("rate [Hz]", "%.2f", rate);
  stat.addf("expected rate [Hz]", "%.2f", config_.expected_rate);
  stat.add("samples published", published_);
  stat.add("mag published", mags_);
  stat.add("pressure published", pressures_);
  stat.add("steps published", steps_);
  stat.add("bytes", c.bytes);
  stat.add("frames", c.frames);
  stat.add("checksum errors", c.checksum_errors);
  stat.add("resyncs", c.resyncs);
  stat.add("bytes skipped", c.bytes_skipped);
  stat.add("sequence gaps", c.sequence_gaps);
  stat.add("frames lost", c.frames_lost);
  stat.add("unpaired frames", c.unpaired);
  stat.add("unknown frames", c.unknown_frames);
  stat.add("time gaps", time_gaps_);
  stat.addf("longest gap [s]", "%.3f", longest_gap_);
  stat.add("connects", connects_);
  stat.add("link losses", link_losses_);
  const ByteClock& byte_clock = byte_stamper_.clock();
  stat.add("clock mapping resets", mapper_.resets() + byte_stamper_.mapper().resets());
  stat.addf("clock skew [ppm]", "%.1f", (mapper_.skew() - 1.0) * 1e6);
  stat.add("bytes per period", byte_clock.bytesPerPeriod());
  stat.add("byte clock: rate changes", byte_clock.rateChanges());
  if (byte_clock.learned()) {
    stat.addf("byte clock: measured rate [Hz]", "%.2f", byte_clock.measuredRate());
    stat.addf("byte clock: stamped at [Hz]", "%.2f", 1.0 / byte_clock.period());
  } else {
    stat.add("byte clock: measured rate [Hz]", "not learned");
    stat.add("byte clock: stamped at [Hz]", "not learned");
  }
  stat.addf("byte clock skew [ppm]", "%.1f", (byte_stamper_.mapper().skew() - 1.0) * 1e6);
  stat.add("last error", last_error_);
  if (const auto* csv = dynamic_cast<const CsvStreamParser*>(parser_.get()))
    stat.add("last malformed line", csv->lastError().empty() ? "none" : csv->lastError());
  stat.add("message pool misses",
           imu_pool_.misses() + mag_pool_.misses() + pressure_pool_.misses());
}

}  // namespace pdr_driver
