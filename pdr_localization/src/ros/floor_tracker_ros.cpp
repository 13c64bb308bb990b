#include "pdr_localization/ros/floor_tracker_ros.h"

#include <std_msgs/Int32.h>

#include "pdr_driver/ros/params.h"
#include "pdr_localization/ros/field_range_params.h"
#include "pdr_localization/ros/map_loader_ros.h"

namespace pdr_localization {

using pdr_driver::paramInRange;

FloorTrackerConfig readFloorTrackerConfig(const ros::NodeHandle& pnh) {
  FloorTrackerConfig c;
  c.floor_bounds = readFloorBounds(pnh);
  c.start_floor = paramInRange<int>(pnh, "floor", c.start_floor, 0,
                                    static_cast<int>(c.floor_bounds.size()) - 2);
  readFieldRanges(pnh, floorTrackerRanges(), c);
  return c;
}

FloorTrackerRos::FloorTrackerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), tracker_(readFloorTrackerConfig(pnh)) {
  floor_pub_ = nh_.advertise<std_msgs::Int32>("floor", 1, true);
  publishFloor();  // the start floor, latched
  pressure_sub_ = nh_.subscribe("imu/pressure", 200, &FloorTrackerRos::pressureCallback, this);
  updater_ = std::make_unique<pdr_driver::DiagnosticsUpdater>(nh_, pnh_, pnh_.getNamespace());
  updater_->setHardwareID("none");
  updater_->add("floor", this, &FloorTrackerRos::diagnose);
  diag_timer_ =
      nh_.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_->update(); });
}

void FloorTrackerRos::pressureCallback(const sensor_msgs::FluidPressure& msg) {
  const PressureUpdate u = tracker_.update(msg.header.stamp.toSec(), msg.fluid_pressure);
  if (u == PressureUpdate::kRejected) {
    ROS_WARN_THROTTLE(5.0, "floor_tracker: pressure %g Pa rejected (outside 300..1100 hPa)",
                      msg.fluid_pressure);
  } else if (u == PressureUpdate::kTimeNotRising) {
    ROS_WARN_THROTTLE(5.0,
                      "floor_tracker: pressure stamp did not advance (bag loop?): holds "
                      "restarted");
  }
  if (tracker_.floor() != published_floor_) {
    ROS_INFO("floor_tracker: floor %d -> %d (altitude %.2f m)", published_floor_, tracker_.floor(),
             tracker_.altitude());
    publishFloor();
  }
}

void FloorTrackerRos::publishFloor() {
  std_msgs::Int32 m;
  m.data = tracker_.floor();
  floor_pub_.publish(m);
  published_floor_ = m.data;
}

void FloorTrackerRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const FloorTrackerCounters& c = tracker_.counters();
  if (c.samples == 0) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "still waiting for data on imu/pressure");
  } else if (!tracker_.referenced()) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "referencing the start floor");
  } else {
    stat.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "on floor %d", tracker_.floor());
  }
  stat.add("floor", tracker_.floor());
  stat.add("floors", tracker_.floors());
  stat.addf("altitude [m]", "%.2f", tracker_.altitude());
  stat.addf("raw altitude [m]", "%.2f", tracker_.rawAltitude());
  stat.add("floor changes", c.changes);
  stat.add("samples", c.samples);
  stat.add("samples rejected", c.rejected);
  stat.add("time resets", c.time_resets);
  stat.add("clamped", c.clamped);
  stat.add("re-references", c.rereferences);
  stat.add("spikes (samples off the median)", c.spikes);
}

}  // namespace pdr_localization
