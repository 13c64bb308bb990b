// The imu_driver node's ROS layer: reads the port, runs the parser, maps device time to ROS
// time, publishes imu/data_raw, imu/mag, pdr/step_events, reconnects and reports diagnostics.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <memory>
#include <string>

#include "pdr_driver/driver_config.h"
#include "pdr_driver/time_mapper.h"

namespace pdr_driver {

// Reads the private parameters into a config (not yet validated).
DriverConfig readDriverConfig(const ros::NodeHandle& pnh);

class ImuDriver {
 public:
  ImuDriver(ros::NodeHandle& nh, const DriverConfig& config);
  // Runs until ros::ok() is false. Never throws on I/O problems.
  void spin();

 private:
  enum class LinkState { kWaiting, kConnected };
  void tryConnect(double now);
  void linkLost(const std::string& why, double now);
  void handleBytes(const uint8_t* data, std::size_t size, double host_time);
  double stampFor(const ImuSample& s, std::size_t index, std::size_t count, double host_time);
  void publish(const ImuSample& s, double stamp);
  void publishMag(const Eigen::Vector3d& mag, double stamp);
  void publishStep(const OnboardStep& e, double stamp);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  DriverConfig config_;
  ros::Publisher imu_pub_, mag_pub_, step_pub_;
  diagnostic_updater::Updater updater_;
  std::unique_ptr<Transport> transport_;
  std::unique_ptr<StreamParser> parser_;
  DeviceTimeMapper mapper_;
  // WitMotion without time frames: the byte stream position as device clock, with its own
  // mapping (the nominal rate may be off by more than a crystal's drift).
  ByteClock byte_clock_;
  DeviceTimeMapper byte_mapper_;
  bool have_byte_t_ = false;
  double last_byte_t_ = 0.0;
  BurstStamper burst_;
  ReconnectBackoff backoff_;

  LinkState state_ = LinkState::kWaiting;
  double next_attempt_ = 0.0;
  double last_data_ = 0.0;
  double last_stamp_ = 0.0;
  double last_sample_stamp_ = 0.0;
  bool have_sample_ = false;
  std::string last_error_ = "none";
  uint64_t connects_ = 0, link_losses_ = 0, published_ = 0, mags_ = 0, steps_ = 0;
  uint64_t time_gaps_ = 0;
  double longest_gap_ = 0.0;
  uint64_t rate_count_ = 0;
  double rate_since_ = 0.0;
  std::string device_;
};

}  // namespace pdr_driver
