#include "pdr_localization/ros/step_refusals.h"

#include <ros/ros.h>

#include "pdr_localization/motion_model.h"
#include "pdr_localization/ros/conversions.h"

namespace pdr_localization {

bool StepRefusals::accept(const pdr_msgs::Step& msg) {
  const std::string invalid = invalidStepInput(ros_conv::stepFromMsg(msg));
  if (invalid.empty()) return true;
  ++count_;
  // As ROS_WARN_THROTTLE decides: a period after the last warning, or ROS time gone back.
  const double now = ros::Time::now().toSec();
  if (now >= last_warning_ + kWarningPeriod || now < last_warning_) {
    last_warning_ = now;
    ROS_WARN("%s: step %u refused: %s (%ld so far; in diagnostics)", node_.c_str(), msg.event.index,
             invalid.c_str(), count_);
  }
  return false;
}

}  // namespace pdr_localization
