// step_node: imu/data (oriented: orientation body -> ENU) -> pdr/step_events (pdr_msgs/StepEvent),
// debug topics pdr/moving_index and pdr/forward_velocity (std_msgs/Float64), diagnostics.
// Uses FusionPipeline::processOriented (moving index + step detector). A yaw variance at or
// above ~heading_invalid_variance (attitude_node reports 1e6 without a gyroscope) flags the
// steps' heading invalid. Header stamps only, never wall time. When imu/mag
// (sensor_msgs/MagneticField, body frame) is published, each step carries the field's direction
// over it (field_yaw, field_valid), each imu/data sample taking its field by stamp (ImuMagSync:
// while imu/mag is published, a sample waits for its field, at most 0.1 s of data).
// The same class runs in step_node and in the nodelet pdr_fusion/StepNodelet; messages go out as
// shared pointers (no copy inside a nodelet manager); the per-sample debug topics come from a
// message pool and are only filled while someone subscribes.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <pdr_msgs/StepEvent.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <std_msgs/Float64.h>

#include <memory>

#include "pdr_driver/ros/diagnostics_updater.h"
#include "pdr_driver/ros/message_pool.h"
#include "pdr_fusion/fusion_pipeline.h"
#include "pdr_fusion/ros/imu_mag_sync.h"
#include "pdr_fusion/ros/step_rate_task.h"

namespace pdr_fusion {
namespace ros_layer {

pdr_msgs::StepEvent toMsg(const StepEvent& e, const std::string& frame_id);

class StepRos {
 public:
  StepRos(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws ConfigError, ParamError

 private:
  // A sample with its field (ImuMagSync pairs them).
  void onImu(const sensor_msgs::Imu::ConstPtr& msg, const std::optional<Eigen::Vector3d>& mag);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);
  void waitingCheck(const ros::WallTimerEvent&);

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<FusionPipeline> pipeline_;
  ros::Subscriber sub_, mag_sub_;
  ImuMagSync sync_{[this](const sensor_msgs::Imu::ConstPtr& m,
                          const std::optional<Eigen::Vector3d>& mag) { onImu(m, mag); }};
  ros::Publisher moving_pub_, velocity_pub_;
  // Before updater_, which holds it.
  StepRateTask step_rate_{"pdr/step_events topic status", 5.0};  // at most 5 steps/s
  pdr_driver::DiagnosticsUpdater updater_;  // also updates after time went back
  ros::Publisher step_pub_;
  pdr_driver::MessagePool<std_msgs::Float64> float_pool_;
  double heading_invalid_variance_ = 1e5;
  std::uint64_t received_ = 0, no_orientation_ = 0, steps_with_field_ = 0;
  ros::WallTimer waiting_timer_;
};

}  // namespace ros_layer
}  // namespace pdr_fusion
