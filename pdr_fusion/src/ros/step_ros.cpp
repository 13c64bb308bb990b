#include "pdr_fusion/ros/step_ros.h"

#include <std_msgs/Float64.h>

#include <boost/make_shared.hpp>
#include <cmath>

#include "pdr_driver/ros/params.h"
#include "pdr_fusion/ros/param_loader.h"

namespace pdr_fusion {
namespace ros_layer {

pdr_msgs::StepEvent toMsg(const StepEvent& e, const std::string& frame_id) {
  pdr_msgs::StepEvent m;
  m.header.stamp = ros::Time(e.t);
  m.header.frame_id = frame_id;
  m.index = e.index;
  m.period = e.period;
  m.frequency = e.frequency;
  // Frequency of one step from its period, timed to one sample (10 ms at 100 Hz).
  const double dp = 0.01;
  m.frequency_variance = std::pow(dp / (e.period * e.period), 2);
  m.strength = e.strength;
  m.strength_variance = std::pow(0.1 * e.strength, 2);
  m.vertical_p2p = e.vertical_p2p;
  m.heading = e.heading;
  m.heading_variance = e.heading_variance;
  m.heading_valid = e.heading_valid;
  m.length_onboard = 0.0;
  m.field_valid = std::isfinite(e.field_yaw);
  m.field_yaw = m.field_valid ? e.field_yaw : 0.0;
  return m;
}

StepRos::StepRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), updater_(nh, pnh, pnh.getNamespace()) {
  pipeline_ = std::make_unique<FusionPipeline>(loadPipelineConfig(pnh));
  heading_invalid_variance_ =
      pdr_driver::paramInRange(pnh_, "heading_invalid_variance", heading_invalid_variance_, 0.0,
                               pdr_driver::kInf, pdr_driver::Interval::LowOpen);
  updater_.setHardwareID(pdr_driver::param<std::string>(pnh_, "hardware_id", "imu"));
  step_pub_ = nh_.advertise<pdr_msgs::StepEvent>("pdr/step_events", 50);
  moving_pub_ = nh_.advertise<std_msgs::Float64>("pdr/moving_index", 50);
  velocity_pub_ = nh_.advertise<std_msgs::Float64>("pdr/forward_velocity", 50);
  updater_.add(step_rate_);
  // The rate window starts with the first data and restarts when time went back (a bag that
  // loops) instead of spanning the jump.
  updater_.onWindowRestart([this] { step_rate_.clear_window(); });
  updater_.add("steps", this, &StepRos::diagnose);
  sub_ = nh_.subscribe("imu/data", 200, &ImuMagSync::addImu, &sync_);
  mag_sub_ = nh_.subscribe("imu/mag", 200, &ImuMagSync::addMag, &sync_);
  waiting_timer_ = nh_.createWallTimer(ros::WallDuration(5.0), &StepRos::waitingCheck, this);
}

void StepRos::waitingCheck(const ros::WallTimerEvent&) {
  if (received_ == 0) {
    ROS_WARN_THROTTLE(30, "step_node: still waiting for data on %s", sub_.getTopic().c_str());
  }
}

void StepRos::onImu(const sensor_msgs::Imu::ConstPtr& msg,
                    const std::optional<Eigen::Vector3d>& mag) {
  ++received_;
  if (msg->orientation_covariance[0] == -1.0) {
    ++no_orientation_;  // raw data on imu/data: nothing to use
    updater_.update();
    return;
  }
  OrientedSample s;
  s.t = msg->header.stamp.toSec();
  s.accel = Eigen::Vector3d(msg->linear_acceleration.x, msg->linear_acceleration.y,
                            msg->linear_acceleration.z);
  s.has_gyro = msg->angular_velocity_covariance[0] != -1.0;
  s.gyro = s.has_gyro ? Eigen::Vector3d(msg->angular_velocity.x, msg->angular_velocity.y,
                                        msg->angular_velocity.z)
                      : Eigen::Vector3d::Zero();
  s.orientation = Eigen::Quaterniond(msg->orientation.w, msg->orientation.x, msg->orientation.y,
                                     msg->orientation.z);
  s.yaw_variance = msg->orientation_covariance[8];
  s.heading_valid = s.yaw_variance < heading_invalid_variance_;
  s.mag = mag;
  const auto out = pipeline_->processOriented(s);
  if (out) {
    for (const auto& e : out->steps) {
      if (std::isfinite(e.field_yaw)) ++steps_with_field_;
      // A few per second: a fresh message each, shared with the subscribers.
      step_pub_.publish(boost::make_shared<pdr_msgs::StepEvent>(toMsg(e, msg->header.frame_id)));
      step_rate_.tick();
    }
    if (moving_pub_.getNumSubscribers() > 0) {
      const std_msgs::Float64::Ptr m = float_pool_.acquire();
      m->data = out->moving_index;
      moving_pub_.publish(m);
    }
    if (velocity_pub_.getNumSubscribers() > 0) {
      const std_msgs::Float64::Ptr m = float_pool_.acquire();
      m->data = out->forward_velocity;
      velocity_pub_.publish(m);
    }
  }
  updater_.update();
}

void StepRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const PipelineCounters& c = pipeline_->counters();
  using diagnostic_msgs::DiagnosticStatus;
  if (received_ == 0) {
    stat.summary(DiagnosticStatus::WARN, "no data on imu/data yet");
  } else if (no_orientation_ == received_) {
    stat.summary(DiagnosticStatus::ERROR, "imu/data carries no orientation (is attitude_node up?)");
  } else if (pipeline_->forwardAxisMismatched()) {
    stat.summary(DiagnosticStatus::WARN, pipeline_->forwardAxisWarning() +
                                             ": is the sensor mounted as configured? "
                                             "(forward_axis: auto uses the estimate)");
  } else {
    stat.summary(DiagnosticStatus::OK, "detecting");
  }
  stat.add("samples received", received_);
  stat.add("samples without orientation", no_orientation_);
  stat.add("non-finite samples skipped", c.non_finite);
  stat.add("duplicate stamps", c.zero_dt);
  stat.add("gaps (integrators reset)", c.gaps);
  stat.add("steps inferred inside gaps", c.bridged_steps);
  stat.add("time jumps backwards (filters reset)", c.time_backwards);
  stat.add("steps", c.steps);
  stat.add("steps with the field direction (imu/mag)", steps_with_field_);
  stat.add("method", toString(pipeline_->config().steps.method));
  stat.add("placement", toString(pipeline_->config().placement));
  stat.add("forward axis from the walk", pipeline_->forwardAxisState());
  stat.add("message pool misses", float_pool_.misses());
}

}  // namespace ros_layer
}  // namespace pdr_fusion
