// attitude_node: imu/data_raw [+ imu/mag] -> imu/data (orientation body -> ENU with covariance,
// calibrated acceleration, bias-corrected rates), imu/heading (std_msgs/Float64, ENU yaw [rad]
// of the walker's forward direction), imu/calibration (pdr_msgs/ImuCalibration, latched: the
// sensor error model applied to every sample and where it came from), diagnostics. Runs the whole
// FusionPipeline (its step detector gates the gyro-bias learning). Header stamps only, never wall
// time. The same class runs in attitude_node and in the nodelet pdr_fusion/AttitudeNodelet: outputs
// are published as shared pointers from a message pool (no copy inside a nodelet manager, no
// allocation per sample); imu/heading is only filled while someone subscribes.
// ~heading/mag_offset_store with ~heading/mag_hard_iron running: the running estimate is written
// into the store every ~heading/mag_offset_store_interval seconds of data while it is known, and
// when the node (or nodelet) is destroyed at shutdown; a write that fails is logged (ROS_ERROR,
// the path named) and the node goes on. Only this node writes it: it sees the raw stream.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <diagnostic_updater/publisher.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <std_msgs/Float64.h>

#include <memory>

#include "pdr_driver/ros/diagnostics_updater.h"
#include "pdr_driver/ros/message_pool.h"
#include "pdr_fusion/calibration/mag_offset_store.h"
#include "pdr_fusion/fusion_pipeline.h"
#include "pdr_fusion/ros/imu_mag_sync.h"
#include "pdr_fusion/ros/param_loader.h"

namespace pdr_fusion {
namespace ros_layer {

class AttitudeRos {
 public:
  // Throws ConfigError or pdr_driver::ParamError on an invalid parameter (param_loader.h).
  AttitudeRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~AttitudeRos();  // the running estimate into the store

 private:
  // A sample with its field (ImuMagSync pairs them).
  void onImu(const sensor_msgs::Imu::ConstPtr& msg, const std::optional<Eigen::Vector3d>& mag);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);
  void waitingCheck(const ros::WallTimerEvent&);

  void publishCalibration();
  // The offset in use [uT] and where it came from, for the diagnostics.
  std::string offsetInUse() const;
  // The running estimate, or nullopt while it is not known (or not running).
  std::optional<Eigen::Vector3d> runningEstimate() const;

  ros::NodeHandle nh_, pnh_;
  CalibrationSource calibration_source_;  // before config_: these two filled while it is loaded
  MagOffsetSource mag_offset_source_;
  PipelineConfig config_;
  std::unique_ptr<calibration::MagOffsetStore> store_;  // with a store and running only
  std::unique_ptr<FusionPipeline> pipeline_;
  ros::Subscriber imu_sub_, mag_sub_;
  ros::Publisher heading_pub_, calibration_pub_;
  pdr_driver::DiagnosticsUpdater updater_;  // also updates after time went back
  double min_freq_ = 50.0, max_freq_ = 1000.0;
  std::unique_ptr<diagnostic_updater::DiagnosedPublisher<sensor_msgs::Imu>> imu_pub_;
  pdr_driver::MessagePool<sensor_msgs::Imu> imu_pool_;
  pdr_driver::MessagePool<std_msgs::Float64> heading_pool_;
  ImuMagSync sync_{[this](const sensor_msgs::Imu::ConstPtr& m,
                          const std::optional<Eigen::Vector3d>& mag) { onImu(m, mag); }};
  bool any_gyro_ = false;
  std::uint64_t received_ = 0, no_gyro_ = 0;
  std::uint64_t off_clock_ = 0;   // samples stamped more than kStampClockLimit from ROS time
  ros::WallTimer waiting_timer_;  // only for the "still waiting for data" message
};

}  // namespace ros_layer
}  // namespace pdr_fusion
