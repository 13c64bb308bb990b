#include "pdr_localization/ros/smoothed_path_ros.h"

#include <nav_msgs/Path.h>

#include <algorithm>
#include <boost/make_shared.hpp>
#include <utility>

#include "pdr_localization/ros/conversions.h"

namespace pdr_localization {

SmoothedPathRos::SmoothedPathRos(ros::NodeHandle nh, const SmoothedPathConfig& config,
                                 std::function<const ParticleFilter*()> filter)
    : config_(config), filter_(std::move(filter)), schedule_(config.period) {
  pub_ = nh.advertise<nav_msgs::Path>("pdr/smoothed_path", 2, true);
  srv_ = nh.advertiseService("publish_smoothed_path", &SmoothedPathRos::serve, this);
  if (config_.idle > 0.0) {
    idle_timer_ = nh.createWallTimer(ros::WallDuration(std::max(0.05, config_.idle / 4.0)),
                                     [this](const ros::WallTimerEvent&) { idleCheck(); });
  }
}

void SmoothedPathRos::restart(double t) {
  const ParticleFilter* f = filter_();
  if (!f) return;
  stamps_.start(f->stats().steps, t);
  schedule_.restart();
  publish();
}

void SmoothedPathRos::redrawn(const std::vector<SmoothedPoint>& before) {
  const ParticleFilter* f = filter_();
  if (!f || !stamps_.started()) return;
  stamps_.redrawn(before, f->stats().steps);
  schedule_.restart();
  publish();
}

void SmoothedPathRos::step(double t) {
  stamps_.add(t);
  last_step_wall_ = ros::WallTime::now();
  if (schedule_.stepDue(t)) publish();
}

void SmoothedPathRos::idleCheck() {
  if (schedule_.stale() && (ros::WallTime::now() - last_step_wall_).toSec() >= config_.idle)
    publish();
}

bool SmoothedPathRos::publish() {
  const ParticleFilter* f = filter_();
  if (!f || !f->initialized() || !stamps_.started()) return false;
  const ros::WallTime start = ros::WallTime::now();
  // The whole walk is smoothed (each point needs today's weights), but only the newest
  // max_length points are dated and converted: those published.
  const std::vector<StampedPose2d> track =
      stamps_.date(f->smoothedTrack(), static_cast<std::size_t>(config_.max_length));
  const auto msg = boost::make_shared<nav_msgs::Path>(ros_conv::toPathMsg(track, config_.frame));
  last_ms_ = (ros::WallTime::now() - start).toSec() * 1e3;
  max_ms_ = std::max(max_ms_, last_ms_);
  last_poses_ = msg->poses.size();
  ++publications_;
  pub_.publish(msg);
  if (!track.empty()) schedule_.computed(track.back().t);
  return true;
}

bool SmoothedPathRos::serve(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  res.success = publish();
  res.message = res.success
                    ? std::to_string(last_poses_) + " poses in " + std::to_string(last_ms_) + " ms"
                    : "no initialised filter yet (a map and an initial pose first)";
  return true;
}

void SmoothedPathRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) const {
  if (const ParticleFilter* f = filter_()) {
    stat.add("lineage [MB]", f->lineageBytes() / 1e6);
    stat.add("lineage peak [MB]", f->lineagePeakBytes() / 1e6);
  }
  stat.add("smoothed path publications", publications_);
  stat.add("smoothed path poses", last_poses_);
  stat.add("smoothing last [ms]", last_ms_);
  stat.add("smoothing max [ms]", max_ms_);
}

}  // namespace pdr_localization
