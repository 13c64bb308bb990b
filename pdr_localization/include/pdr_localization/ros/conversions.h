// Core <-> ROS message conversions.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <pdr_msgs/Step.h>

#include <string>
#include <vector>

#include "pdr_localization/motion_model.h"
#include "pdr_localization/occupancy_grid.h"
#include "pdr_localization/smoothed_track.h"

namespace pdr_localization {
namespace ros_conv {

nav_msgs::OccupancyGrid toMsg(const OccupancyGrid& grid, const std::string& frame_id,
                              const ros::Time& stamp);
// Throws std::invalid_argument on a size / data mismatch or a non-positive resolution.
OccupancyGrid fromMsg(const nav_msgs::OccupancyGrid& msg);

geometry_msgs::Quaternion yawToQuaternion(double yaw);
double quaternionToYaw(const geometry_msgs::Quaternion& q);
geometry_msgs::Pose pose2d(double x, double y, double yaw);

// A track (the smoothed one: StepStamps::date) as nav_msgs/Path in frame_id: one pose per point
// with a finite x, y and yaw (a point where every ancestor weighed 0 is left out), each dated
// ros::Time(t + time_offset), the path by the track's last point. Empty track: empty path, stamp 0.
nav_msgs::Path toPathMsg(const std::vector<StampedPose2d>& track, const std::string& frame_id,
                         double time_offset = 0.0);

// Step message -> filter input (stamp in seconds, heading and variances as given).
StepInput stepFromMsg(const pdr_msgs::Step& msg);

}  // namespace ros_conv
}  // namespace pdr_localization
