// Core <-> ROS message conversions.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <nav_msgs/OccupancyGrid.h>
#include <pdr_msgs/Step.h>

#include <string>

#include "pdr_localization/motion_model.h"
#include "pdr_localization/occupancy_grid.h"

namespace pdr_localization {
namespace ros_conv {

nav_msgs::OccupancyGrid toMsg(const OccupancyGrid& grid, const std::string& frame_id,
                              const ros::Time& stamp);
// Throws std::invalid_argument on a size / data mismatch or a non-positive resolution.
OccupancyGrid fromMsg(const nav_msgs::OccupancyGrid& msg);

geometry_msgs::Quaternion yawToQuaternion(double yaw);
double quaternionToYaw(const geometry_msgs::Quaternion& q);
geometry_msgs::Pose pose2d(double x, double y, double yaw);

// Step message -> filter input (stamp in seconds, heading and variances as given).
StepInput stepFromMsg(const pdr_msgs::Step& msg);

}  // namespace ros_conv
}  // namespace pdr_localization
