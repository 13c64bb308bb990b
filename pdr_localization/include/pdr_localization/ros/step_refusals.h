// The steps a node refuses (invalidStepInput: a NaN length or heading, a negative length, from a
// replayed bag or another publisher), one place for dead_reckoning and particle_filter: each is
// counted for the node's diagnostics and warned about, at most once per 5 s of ROS time.
#pragma once

#include <pdr_msgs/Step.h>

#include <string>

namespace pdr_localization {

class StepRefusals {
 public:
  // `node`: the name the warnings start with ("dead_reckoning").
  explicit StepRefusals(std::string node) : node_(std::move(node)) {}

  // True when the step can be integrated; else it is counted, warned about (throttled) and
  // false is returned.
  bool accept(const pdr_msgs::Step& msg);

  // The steps refused so far.
  long count() const { return count_; }

  static constexpr double kWarningPeriod = 5.0;  // [s] of ROS time between two warnings

 private:
  std::string node_;
  long count_ = 0;
  // ROS time [s] of the last warning. Each instance has its own (ROS_WARN_THROTTLE's is one per
  // line of code: two nodes in one nodelet manager sharing this code would silence each other).
  double last_warning_ = 0.0;
};

}  // namespace pdr_localization
