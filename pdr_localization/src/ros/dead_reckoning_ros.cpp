#include "pdr_localization/ros/dead_reckoning_ros.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>

#include <boost/make_shared.hpp>

#include "pdr_driver/ros/params.h"
#include "pdr_localization/ros/conversions.h"

namespace pdr_localization {

using pdr_driver::param;

DeadReckoningRos::DeadReckoningRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  odom_frame_ = pdr_driver::frameParam(pnh_, "odom_frame", "odom");
  base_frame_ = pdr_driver::frameParam(pnh_, "base_frame", "base_link");
  publish_tf_ = param<bool>(pnh_, "publish_tf", true);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("pdr/odom", 100);
  step_sub_ = nh_.subscribe("pdr/steps", 100, &DeadReckoningRos::stepCallback, this);
  updater_ = std::make_unique<pdr_driver::DiagnosticsUpdater>(nh_, pnh_, pnh_.getNamespace());
  updater_->setHardwareID("none");
  updater_->add("dead reckoning", this, &DeadReckoningRos::diagnose);
  diag_timer_ =
      nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_->update(); });
}

void DeadReckoningRos::stepCallback(const pdr_msgs::Step& msg) {
  if (!refused_.accept(msg)) return;
  const ros::Time stamp = msg.event.header.stamp;
  if (!last_stamp_.isZero() && stamp < last_stamp_) {
    ROS_WARN("dead_reckoning: step stamp went back %.3f s (bag loop?): position reset",
             (last_stamp_ - stamp).toSec());
    dr_.reset();
    ++resets_;
  }
  last_stamp_ = stamp;
  dr_.update(msg.length, msg.length_variance, msg.event.heading, msg.event.heading_variance);
  const nav_msgs::Odometry::Ptr odom_msg = boost::make_shared<nav_msgs::Odometry>();  // per step
  nav_msgs::Odometry& odom = *odom_msg;
  odom.header.stamp = stamp;
  odom.header.frame_id = odom_frame_;
  odom.child_frame_id = base_frame_;
  odom.pose.pose = ros_conv::pose2d(dr_.x(), dr_.y(), dr_.heading());
  odom.pose.covariance[0] = dr_.covariance()(0, 0);
  odom.pose.covariance[1] = odom.pose.covariance[6] = dr_.covariance()(0, 1);
  odom.pose.covariance[7] = dr_.covariance()(1, 1);
  odom.pose.covariance[35] = msg.event.heading_variance;
  if (msg.event.period > 0.0) odom.twist.twist.linear.x = msg.length / msg.event.period;
  odom_pub_.publish(odom_msg);
  if (publish_tf_) {
    geometry_msgs::TransformStamped t;
    t.header = odom.header;
    t.child_frame_id = base_frame_;
    t.transform.translation.x = dr_.x();
    t.transform.translation.y = dr_.y();
    t.transform.rotation = odom.pose.pose.orientation;
    tf_.sendTransform(t);
  }
}

void DeadReckoningRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  if (dr_.steps() == 0) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "still waiting for data on pdr/steps");
  } else {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "integrating steps");
  }
  stat.add("steps", dr_.steps());
  stat.add("distance [m]", dr_.distance());
  stat.add("time resets", resets_);
  stat.add("steps refused (not finite, negative length)", refused_.count());
}

}  // namespace pdr_localization
