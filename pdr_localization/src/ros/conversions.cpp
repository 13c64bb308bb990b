#include "pdr_localization/ros/conversions.h"

#include <cmath>
#include <stdexcept>

namespace pdr_localization {
namespace ros_conv {

geometry_msgs::Quaternion yawToQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.w = std::cos(0.5 * yaw);
  q.z = std::sin(0.5 * yaw);
  q.x = q.y = 0.0;
  return q;
}

double quaternionToYaw(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

geometry_msgs::Pose pose2d(double x, double y, double yaw) {
  geometry_msgs::Pose p;
  p.position.x = x;
  p.position.y = y;
  p.position.z = 0.0;
  p.orientation = yawToQuaternion(yaw);
  return p;
}

nav_msgs::OccupancyGrid toMsg(const OccupancyGrid& grid, const std::string& frame_id,
                              const ros::Time& stamp) {
  nav_msgs::OccupancyGrid msg;
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.info.map_load_time = stamp;
  msg.info.width = grid.width();
  msg.info.height = grid.height();
  msg.info.resolution = static_cast<float>(grid.resolution());
  msg.info.origin = pose2d(grid.info().origin_x, grid.info().origin_y, grid.info().origin_yaw);
  msg.data = grid.data();
  return msg;
}

OccupancyGrid fromMsg(const nav_msgs::OccupancyGrid& msg) {
  GridInfo info;
  info.width = static_cast<int>(msg.info.width);
  info.height = static_cast<int>(msg.info.height);
  info.resolution = msg.info.resolution;
  info.origin_x = msg.info.origin.position.x;
  info.origin_y = msg.info.origin.position.y;
  info.origin_yaw = quaternionToYaw(msg.info.origin.orientation);
  if (msg.data.size() != static_cast<std::size_t>(msg.info.width) * msg.info.height) {
    throw std::invalid_argument(
        "OccupancyGrid message: data has " + std::to_string(msg.data.size()) +
        " cells, width x height = " + std::to_string(msg.info.width * msg.info.height));
  }
  OccupancyGrid grid(info);
  grid.data() = msg.data;
  return grid;
}

nav_msgs::Path toPathMsg(const std::vector<StampedPose2d>& track, const std::string& frame_id,
                         double time_offset) {
  nav_msgs::Path path;
  path.header.frame_id = frame_id;
  if (track.empty()) return path;
  path.header.stamp = ros::Time(track.back().t + time_offset);
  path.poses.reserve(track.size());
  for (const StampedPose2d& p : track) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) continue;
    geometry_msgs::PoseStamped ps;
    ps.header.frame_id = frame_id;
    ps.header.stamp = ros::Time(p.t + time_offset);
    ps.pose = pose2d(p.x, p.y, p.yaw);
    path.poses.push_back(ps);
  }
  return path;
}

StepInput stepFromMsg(const pdr_msgs::Step& msg) {
  StepInput s;
  s.t = msg.event.header.stamp.toSec();
  s.length = msg.length;
  s.length_variance = msg.length_variance;
  s.heading = msg.event.heading;
  s.heading_variance = msg.event.heading_variance;
  if (msg.event.field_valid) s.mag_yaw = msg.event.field_yaw;
  return s;
}

}  // namespace ros_conv
}  // namespace pdr_localization
