// dead_reckoning node: pdr/steps -> pdr/odom and tf odom -> base_link.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <pdr_msgs/Step.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <string>

#include "pdr_driver/ros/diagnostics_updater.h"
#include "pdr_localization/dead_reckoning.h"
#include "pdr_localization/ros/step_refusals.h"

namespace pdr_localization {

class DeadReckoningRos {
 public:
  DeadReckoningRos(ros::NodeHandle nh, ros::NodeHandle pnh);  // throws pdr_driver::ParamError

 private:
  void stepCallback(const pdr_msgs::Step& msg);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, pnh_;
  ros::Subscriber step_sub_;
  ros::Publisher odom_pub_;
  ros::Timer diag_timer_;
  tf2_ros::TransformBroadcaster tf_;
  std::unique_ptr<pdr_driver::DiagnosticsUpdater> updater_;  // also after time went back
  std::string odom_frame_, base_frame_;
  bool publish_tf_ = true;
  DeadReckoning dr_;
  ros::Time last_stamp_;
  long resets_ = 0;
  StepRefusals refused_{"dead_reckoning"};  // steps that cannot be integrated
};

}  // namespace pdr_localization
