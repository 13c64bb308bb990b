// diagnostic_updater::Updater whose update() also publishes when ROS time went back. The stock
// update() waits until ros::Time::now() passes the time it planned for its next publication; with
// use_sim_time and a bag that loops (rosbag play --loop) that lies a whole pass ahead, and a
// node's diagnostics would stop for as long. Used by the nodes that call update() (driver,
// attitude, steps, dead reckoning, particle filter, map loader; step_length publishes with
// force_update()).
//
// A rate task (diagnostic_updater's FrequencyStatus, inside a HeaderlessTopicDiagnostic or a
// DiagnosedPublisher) measures over its last publications' times: after a jump back its window
// would reach into the old pass, a negative duration and a negative rate for as many
// publications as the window holds. A node registers such a task's clear_window() with
// onWindowRestart(): the windows then restart at the jump, and the next publication comes one
// ~diagnostic_period later, with that much of the new pass in the windows. Without a registered
// reset the diagnostics go out at once after the jump.
// The same resets run at the first update() with a non-zero ROS time (a node calls update() from
// its data callback), and the first publication comes a period later: a window starts when the
// data does, not when the node was constructed, which with use_sim_time is t = 0 before the
// first /clock (the first reports of a bag starting at 1000 s measured a rate over 1000 s) and
// without it any wait for the data.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <functional>
#include <utility>
#include <vector>

namespace pdr_driver {

class DiagnosticsUpdater : public diagnostic_updater::Updater {
 public:
  using diagnostic_updater::Updater::Updater;

  // Called at the first update() with a non-zero time and when update() sees ROS time gone
  // back, before anything is published.
  void onWindowRestart(std::function<void()> reset) { resets_.push_back(std::move(reset)); }

  // As Updater::update (at most once per ~diagnostic_period), and after time went back: at once,
  // or one period later when rate windows were restarted (as at the first data).
  void update() {
    const ros::Time now = ros::Time::now();
    const bool first_data = !started_ && !now.isZero() && !resets_.empty();
    if (first_data || now < last_call_) {
      for (const auto& reset : resets_) reset();
      resume_pending_ = true;
      resume_at_ = resets_.empty() ? now : now + ros::Duration(getPeriod());
    }
    started_ = started_ || !now.isZero();
    last_call_ = now;
    if (!resume_pending_) {
      diagnostic_updater::Updater::update();
    } else if (now >= resume_at_) {
      resume_pending_ = false;
      force_update();
    }
  }

 private:
  std::vector<std::function<void()>> resets_;
  ros::Time last_call_;
  bool started_ = false;         // update() has seen a non-zero time
  bool resume_pending_ = false;  // first data or time went back: publish at resume_at_
  ros::Time resume_at_;
};

}  // namespace pdr_driver
