// The node tests' helpers for what other processes do. waitFor spins the global queue until cond()
// holds or `seconds` of wall time passed (a bound on waiting for other processes, never an
// assertion on timing).
#pragma once

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <pdr_msgs/Step.h>
#include <ros/ros.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace pdr_localization {
namespace testing {

inline bool waitFor(const std::function<bool()>& cond, double seconds) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < end) {
    ros::spinOnce();
    if (cond()) return true;
    ros::WallDuration(0.01).sleep();
  }
  return cond();
}

// The messages of a topic as published, each once. roscpp 1.15 hands a subscriber that connects
// while a latched message still waits in the publisher's queue that message twice: the latched
// copy (kept at publish()) and the queued one (sent when the poll thread gets to its queue; with
// no subscriber yet it is not woken, so that takes up to its 100 ms poll timeout). A message
// equal to the last one from the same publisher (but for header.seq, which the publisher
// rewrites in its queue) is such a copy: counted in `repeats`, not kept.
template <typename M>
struct Published {
  std::vector<M> msgs;
  int repeats = 0;
  void cb(const ros::MessageEvent<M const>& e) {
    M m = *e.getConstMessage();
    M& last = last_[e.getPublisherName()];
    m.header.seq = last.header.seq;
    if (m == last) {
      ++repeats;
      return;
    }
    last = m;
    msgs.push_back(*e.getConstMessage());
  }

 private:
  std::map<std::string, M> last_;  // by publisher, header.seq as the one before
};

// The particle filter's inputs as a test gives them: `initialpose` (latched) and `pdr/steps`.
struct FilterInputs {
  explicit FilterInputs(ros::NodeHandle& nh)
      : init_pub(nh.advertise<geometry_msgs::PoseWithCovarianceStamped>("initialpose", 1, true)),
        step_pub(nh.advertise<pdr_msgs::Step>("pdr/steps", 100)),
        nh_(nh) {}

  ros::Publisher init_pub, step_pub;

  // An initialpose at (x, 2 m) heading east, stamped `stamp`, 0.1 m and 0.03 rad standard
  // deviations (rviz's "2D Pose Estimate" stamps it now).
  void initialPose(const ros::Time& stamp, double x) {
    geometry_msgs::PoseWithCovarianceStamped init;
    init.header.frame_id = "map";
    init.header.stamp = stamp;
    init.pose.pose.position.x = x;
    init.pose.pose.position.y = 2.0;
    init.pose.pose.orientation.w = 1.0;
    init.pose.covariance[0] = init.pose.covariance[7] = 0.01;
    init.pose.covariance[35] = 0.001;
    init_pub.publish(init);
  }

  // True once the filter subscribes to both (and `step_subscribers` nodes in all to the steps)
  // and holds a map: its diagnostics no longer say it waits for one. An initialpose sent before
  // the map is in would be ignored, a step before the filter subscribes lost.
  bool ready(unsigned step_subscribers, double seconds) {
    bool has_map = false;
    ros::Subscriber diag = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 10, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          for (const auto& s : m->status) {
            const std::string suffix = ": particle filter";
            const bool filter =
                s.name.size() >= suffix.size() &&
                s.name.compare(s.name.size() - suffix.size(), suffix.size(), suffix) == 0;
            if (filter && s.message.rfind("still waiting for a map", 0) != 0) has_map = true;
          }
        });
    return waitFor(
        [&] {
          return has_map && init_pub.getNumSubscribers() > 0 &&
                 step_pub.getNumSubscribers() >= step_subscribers;
        },
        seconds);
  }

 private:
  ros::NodeHandle nh_;
};

}  // namespace testing
}  // namespace pdr_localization
