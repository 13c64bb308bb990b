// The step rate in step_node's diagnostics ("pdr/step_events topic status").
// diagnostic_updater's FrequencyStatus reports ERROR ("No events recorded") for a window without
// events, and a walker who stands for a window's length sends no steps: that is no fault. This
// task measures as FrequencyStatus does, the events over the window of its last kWindow reports,
// with the same keys, but standing is OK ("standing: no steps in the window"); a rate above
// max_rate (faster than anybody walks: the detector counts something else) is WARN.
// clear_window() restarts the window now (registered with DiagnosticsUpdater::onWindowRestart).
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <array>
#include <cstdint>
#include <mutex>
#include <string>

namespace pdr_fusion {
namespace ros_layer {

class StepRateTask : public diagnostic_updater::DiagnosticTask {
 public:
  static constexpr std::size_t kWindow = 10;  // reports

  StepRateTask(const std::string& name, double max_rate)
      : DiagnosticTask(name), max_rate_(max_rate) {
    clear_window();
  }

  void tick() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++count_;
  }

  void clear_window() {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    starts_.fill({now, count_});
  }

  void run(diagnostic_updater::DiagnosticStatusWrapper& stat) override {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    const Mark& oldest = starts_[next_];
    const std::uint64_t events = count_ - oldest.count;
    const double window = (now - oldest.stamp).toSec();
    const double rate = window > 0.0 ? events / window : 0.0;
    starts_[next_] = {now, count_};
    next_ = (next_ + 1) % kWindow;
    if (events == 0) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "standing: no steps in the window");
    } else if (rate > max_rate_) {
      stat.summaryf(diagnostic_msgs::DiagnosticStatus::WARN,
                    "%.2f steps/s is faster than anybody walks (max %.2f)", rate, max_rate_);
    } else {
      stat.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "%.2f steps/s", rate);
    }
    stat.add("Events in window", events);
    stat.add("Events since startup", count_);
    stat.add("Duration of window (s)", window);
    stat.add("Actual frequency (Hz)", rate);
    stat.add("Maximum acceptable frequency (Hz)", max_rate_);
  }

 private:
  struct Mark {
    ros::Time stamp;
    std::uint64_t count = 0;
  };
  const double max_rate_;
  std::mutex mutex_;
  std::uint64_t count_ = 0;
  std::array<Mark, kWindow> starts_;  // where each of the last kWindow reports' windows began
  std::size_t next_ = 0;
};

}  // namespace ros_layer
}  // namespace pdr_fusion
