// diagnostic_updater::Updater whose update() also publishes when ROS time went back. The stock
// update() waits until ros::Time::now() passes the time it planned for its next publication; with
// use_sim_time and a bag that loops (rosbag play --loop) that lies a whole pass ahead, and a
// node's diagnostics would stop for as long. Used by the nodes that call update() (driver,
// attitude, steps, dead reckoning, particle filter; step_length publishes with force_update()).
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

namespace pdr_driver {

class DiagnosticsUpdater : public diagnostic_updater::Updater {
 public:
  using diagnostic_updater::Updater::Updater;

  // As Updater::update (at most once per ~diagnostic_period), and at once after time went back.
  void update() {
    const ros::Time now = ros::Time::now();
    if (now < last_call_) {
      force_update();
    } else {
      diagnostic_updater::Updater::update();
    }
    last_call_ = now;
  }

 private:
  ros::Time last_call_;
};

}  // namespace pdr_driver
