// A /clock for rostests with use_sim_time: published every 10 ms of wall time from its own thread,
// running (10 ms of ROS time each) or frozen, set to any time (forward: a long stand passes at
// once; back: a bag that loops). Frozen, the nodes' timers on ROS time do not fire, so what a test
// sees after an event is that event's doing, not a timer's.
#pragma once

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <atomic>
#include <mutex>
#include <thread>

namespace pdr_localization {
namespace testing {

class SimClock {
 public:
  SimClock(ros::NodeHandle& nh, const ros::Time& start)
      : pub_(nh.advertise<rosgraph_msgs::Clock>("/clock", 10)), now_(start) {
    thread_ = std::thread([this] { loop(); });
  }
  ~SimClock() {
    stop_ = true;
    thread_.join();
  }
  SimClock(const SimClock&) = delete;
  SimClock& operator=(const SimClock&) = delete;

  void freeze() {
    std::lock_guard<std::mutex> l(mutex_);
    running_ = false;
  }
  void run() {
    std::lock_guard<std::mutex> l(mutex_);
    running_ = true;
  }
  // Publishes `t` now (and from then on); frozen stays frozen.
  void set(const ros::Time& t) {
    std::lock_guard<std::mutex> l(mutex_);
    now_ = t;
    publish();
  }
  ros::Time now() const {
    std::lock_guard<std::mutex> l(mutex_);
    return now_;
  }

 private:
  void loop() {
    while (!stop_) {
      {
        std::lock_guard<std::mutex> l(mutex_);
        if (running_) now_ += ros::Duration(0.01);
        publish();
      }
      ros::WallDuration(0.01).sleep();
    }
  }
  void publish() {  // with mutex_ held
    rosgraph_msgs::Clock c;
    c.clock = now_;
    pub_.publish(c);
  }

  ros::Publisher pub_;
  mutable std::mutex mutex_;
  ros::Time now_;
  bool running_ = true;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace testing
}  // namespace pdr_localization
