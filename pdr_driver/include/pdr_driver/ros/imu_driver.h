// The imu_driver node's ROS layer: reads the port, runs the parser, maps device time to ROS
// time, publishes imu/data_raw, imu/mag, imu/pressure, pdr/step_events, reconnects and reports
// diagnostics. One class for the imu_driver node (spin() on the main thread) and the
// pdr_driver/ImuDriverNodelet (run() on a thread of its own). Samples are published as shared
// pointers from a message pool: handed over without serialisation inside a nodelet manager, no
// allocation per sample.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "pdr_driver/byte_clock.h"
#include "pdr_driver/driver_config.h"
#include "pdr_driver/ros/diagnostics_updater.h"
#include "pdr_driver/ros/message_pool.h"
#include "pdr_driver/time_mapper.h"

namespace pdr_driver {

// Reads the private parameters into a config (validateConfig still to run); throws ParamError
// (pdr_driver/ros/params.h) naming a parameter of the wrong type or, for the numeric ranges of
// driverRanges(), one outside its range.
DriverConfig readDriverConfig(const ros::NodeHandle& pnh);

class ImuDriver {
 public:
  // nh: topics; pnh: the node's (or nodelet's) private namespace, also its diagnostics name.
  ImuDriver(ros::NodeHandle nh, ros::NodeHandle pnh, const DriverConfig& config);
  // Runs until ros::ok() is false, serving the global callback queue too (standalone node).
  // Never throws on I/O problems.
  void spin();
  // Runs until ros::ok() is false or `stop` is set; leaves the callback queues alone (nodelet).
  void run(const std::atomic<bool>& stop);

 private:
  enum class LinkState { kWaiting, kConnected };
  void tryConnect(double now);
  // Writes config_.witmotion_commands to the module just connected (pauses between them).
  void configureModule();
  void linkLost(const std::string& why, double now);
  void handleBytes(const uint8_t* data, std::size_t size, double host_time);
  double stampFor(const ImuSample& s, std::size_t index, std::size_t count, double host_time);
  // Says once per connection at which rate the byte clock stamps, warning when that is not
  // ~expected_rate.
  void reportByteClockRate();
  void reportByteRateChange();  // the byte clock chose another period while connected
  // [Hz] the rate the stream runs at: the byte clock's once learned, else ~expected_rate.
  double streamRate() const;
  void publish(const ImuSample& s, double stamp);
  void publishMag(const Eigen::Vector3d& mag, double stamp);
  void publishPressure(double pressure, double stamp);
  void publishStep(const OnboardStep& e, double stamp);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);
  void loop(const std::atomic<bool>* stop, bool spin_global_queue);

  DriverConfig config_;
  ros::Publisher imu_pub_, mag_pub_, pressure_pub_, step_pub_;
  DiagnosticsUpdater updater_;
  std::unique_ptr<Transport> transport_;
  std::unique_ptr<StreamParser> parser_;
  DeviceTimeMapper mapper_;
  // WitMotion without time frames: the byte stream position as device clock, with its own
  // mapping (the byte clock learns the module's rate when it is far from ~expected_rate).
  ByteClockStamper byte_stamper_;
  bool byte_rate_reported_ = false;
  uint64_t byte_rate_changes_reported_ = 0;  // the byte clock's rateChanges() last logged
  BurstStamper burst_;
  ReconnectBackoff backoff_;

  LinkState state_ = LinkState::kWaiting;
  double next_attempt_ = 0.0;
  double last_data_ = 0.0;
  double last_stamp_ = 0.0;
  double last_sample_stamp_ = 0.0;
  bool have_sample_ = false;
  std::string last_error_ = "none";
  uint64_t connects_ = 0, link_losses_ = 0, published_ = 0, mags_ = 0, pressures_ = 0, steps_ = 0;
  uint64_t time_gaps_ = 0;
  double longest_gap_ = 0.0;
  uint64_t rate_count_ = 0;
  double rate_since_ = 0.0;
  std::string device_;
  std::string module_config_ = "none (~witmotion_rate 0: the module is left as it is)";
  bool config_failed_ = false;
  std::vector<Message> messages_;  // parser output, reused for every read
  MessagePool<sensor_msgs::Imu> imu_pool_;
  MessagePool<sensor_msgs::MagneticField> mag_pool_;
  MessagePool<sensor_msgs::FluidPressure> pressure_pool_;
};

}  // namespace pdr_driver
