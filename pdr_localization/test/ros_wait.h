// The node tests' wait: spins the global queue until cond() holds or `seconds` of wall time
// passed (a bound on waiting for other processes, never an assertion on timing).
#pragma once

#include <ros/ros.h>

#include <functional>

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

}  // namespace testing
}  // namespace pdr_localization
