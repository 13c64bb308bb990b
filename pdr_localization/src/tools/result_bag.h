// pdr_offline's result.bag: inputs and outputs written as the live nodes publish them, so that
// rosbag play --clock shows the run in rviz and ./pdr report reads it.
#pragma once

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <pdr_msgs/Step.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Float64.h>
#include <std_msgs/Int32.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "pdr_fusion/fusion_pipeline.h"
#include "pdr_localization/dead_reckoning.h"
#include "pdr_localization/occupancy_grid.h"
#include "pdr_localization/offline/offline_runner.h"
#include "pdr_localization/particle_filter.h"
#include "pdr_localization/ros/conversions.h"

namespace pdr_localization {
namespace offline_tool {

// Writes the outputs for rviz as the live nodes publish them.
class ResultBag {
 public:
  ResultBag(const std::string& path, bool enabled) : enabled_(enabled) {
    if (enabled_) bag_.open(path, rosbag::bagmode::Write);
  }
  bool enabled() const { return enabled_; }
  // ROS time must be > 0: a recording whose time starts at t0 <= 0 (a CSV from 0) is shifted by
  // 1 - t0 in the bag (the CSVs keep the input's own times).
  void setFirstTime(double t0) { offset_ = t0 > 0.0 ? 0.0 : 1.0 - t0; }
  ros::Time stampOf(double t) const { return ros::Time(t + offset_); }
  void writeMap(const OccupancyGrid& grid, double t) {
    if (!enabled_) return;
    const ros::Time stamp = stampOf(t);
    auto msg = ros_conv::toMsg(grid, "map", stamp);
    auto header = boost::make_shared<ros::M_string>();
    // A connection header of our own (for latching) must also carry what rosbag would have
    // written: without type, md5sum and definition, rosbag play and rosbag info reject the bag.
    using Grid = nav_msgs::OccupancyGrid;
    (*header)["type"] = ros::message_traits::datatype<Grid>();
    (*header)["md5sum"] = ros::message_traits::md5sum<Grid>();
    (*header)["message_definition"] = ros::message_traits::definition<Grid>();
    (*header)["latching"] = "1";
    (*header)["callerid"] = "/pdr_offline";
    bag_.write("map", stamp, msg, header);
  }
  // floor_tracker's latched `floor` (--barometer): the start floor, then every change.
  void writeFloor(int floor, double t) {
    if (!enabled_) return;
    std_msgs::Int32 msg;
    msg.data = floor;
    bag_.write("floor", stampOf(t), msg);
  }
  void writeImu(const sensor_msgs::Imu& m) {
    if (enabled_) bag_.write("imu/data_raw", m.header.stamp, m);
  }
  // imu/data as attitude_node publishes it (orientation body -> ENU, calibrated rates and
  // acceleration) and step_node's moving index and forward velocity, so replays and
  // ./pdr report show the attitude and the step detection too.
  void writeOriented(const pdr_fusion::PipelineOutput& o) {
    if (!enabled_) return;
    sensor_msgs::Imu m;
    m.header.stamp = stampOf(o.t);
    m.header.frame_id = "imu_link";
    m.orientation.w = o.orientation.w();
    m.orientation.x = o.orientation.x();
    m.orientation.y = o.orientation.y();
    m.orientation.z = o.orientation.z();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        m.orientation_covariance[3 * r + c] = o.orientation_covariance(r, c);
    m.angular_velocity.x = o.gyro.x();
    m.angular_velocity.y = o.gyro.y();
    m.angular_velocity.z = o.gyro.z();
    m.linear_acceleration.x = o.accel.x();
    m.linear_acceleration.y = o.accel.y();
    m.linear_acceleration.z = o.accel.z();
    bag_.write("imu/data", m.header.stamp, m);
    // step_node's debug topics (the report's step figure draws them).
    std_msgs::Float64 v;
    v.data = o.moving_index;
    bag_.write("pdr/moving_index", m.header.stamp, v);
    v.data = o.forward_velocity;
    bag_.write("pdr/forward_velocity", m.header.stamp, v);
  }
  void writeStep(const offline::OfflineStep& s, const offline::OfflinePose& p,
                 const DeadReckoning& odom, const ParticleFilter* filter, bool last) {
    if (!enabled_) return;
    const ros::Time stamp = stampOf(s.t);
    pdr_msgs::Step step;
    step.event.header.stamp = stamp;
    step.event.header.frame_id = "imu_link";
    step.event.index = s.index;
    step.event.period = s.period;
    step.event.frequency = s.frequency;
    step.event.frequency_variance = s.frequency_variance;
    step.event.strength = s.strength;
    step.event.strength_variance = s.strength_variance;
    step.event.vertical_p2p = s.vertical_p2p;
    step.event.heading = s.heading;
    step.event.heading_variance = s.heading_variance;
    step.event.heading_valid = s.heading_valid;
    step.event.field_valid = std::isfinite(s.field_yaw);
    step.event.field_yaw = step.event.field_valid ? s.field_yaw : 0.0;
    step.length = s.length;
    step.length_variance = s.length_variance;
    bag_.write("pdr/steps", stamp, step);

    geometry_msgs::PoseWithCovarianceStamped pose;
    pose.header.stamp = stamp;
    pose.header.frame_id = "map";
    pose.pose.pose = ros_conv::pose2d(p.x, p.y, p.yaw);
    const int idx[3] = {0, 1, 5};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) pose.pose.covariance[idx[r] * 6 + idx[c]] = p.covariance(r, c);
    bag_.write("pdr/pose", stamp, pose);

    if (filter) {
      // At most kCloudPoints living particles (evenly strided) per step keep the bag small.
      geometry_msgs::PoseArray cloud;
      cloud.header = pose.header;
      const auto& ps = filter->particles();
      const std::size_t stride = std::max<std::size_t>(1, ps.size() / kCloudPoints);
      for (std::size_t k = 0; k < ps.size(); k += stride) {
        if (!(ps[k].weight > 0.0)) continue;  // killed by a wall at this step
        cloud.poses.push_back(
            ros_conv::pose2d(ps[k].x, ps[k].y, filter->referenceHeading() + ps[k].heading_offset));
      }
      bag_.write("particlecloud", stamp, cloud);
    }

    geometry_msgs::PoseStamped ps;
    ps.header = pose.header;
    ps.pose = pose.pose.pose;
    path_.header = pose.header;
    path_.poses.push_back(ps);
    // The whole path every kPathEvery steps and at the end (not every step: the bag would grow
    // with the square of the walk).
    if (++steps_ % kPathEvery == 0 || last) bag_.write("pdr/path", stamp, path_);

    // map -> odom as the particle filter computes it, odom -> base_link as dead reckoning.
    const double dyaw = p.yaw - odom.heading();
    const double c = std::cos(dyaw), sn = std::sin(dyaw);
    tf2_msgs::TFMessage tf;
    geometry_msgs::TransformStamped mo;
    mo.header.stamp = stamp;
    mo.header.frame_id = "map";
    mo.child_frame_id = "odom";
    mo.transform.translation.x = p.x - (c * odom.x() - sn * odom.y());
    mo.transform.translation.y = p.y - (sn * odom.x() + c * odom.y());
    mo.transform.rotation = ros_conv::yawToQuaternion(dyaw);
    tf.transforms.push_back(mo);
    geometry_msgs::TransformStamped ob;
    ob.header.stamp = stamp;
    ob.header.frame_id = "odom";
    ob.child_frame_id = "base_link";
    ob.transform.translation.x = odom.x();
    ob.transform.translation.y = odom.y();
    ob.transform.rotation = ros_conv::yawToQuaternion(odom.heading());
    tf.transforms.push_back(ob);
    bag_.write("/tf", stamp, tf);
  }
  // The smoothed track (pdr_offline --smooth) as one nav_msgs/Path on pdr/smoothed_path, written
  // once at the end (dated by its last pose): it exists only once the whole input is seen.
  void writeSmoothedPath(const std::vector<StampedPose2d>& track) {
    if (!enabled_ || track.empty()) return;
    const nav_msgs::Path path = ros_conv::toPathMsg(track, "map", offset_);
    bag_.write("pdr/smoothed_path", path.header.stamp, path);
  }
  void finish() {
    if (!enabled_) return;
    if (!path_.poses.empty() && steps_ % kPathEvery != 0)
      bag_.write("pdr/path", path_.header.stamp, path_);
    bag_.close();
  }

 private:
  static constexpr std::size_t kCloudPoints = 1000;
  static constexpr long kPathEvery = 10;
  bool enabled_;
  double offset_ = 0.0;
  rosbag::Bag bag_;
  nav_msgs::Path path_;
  long steps_ = 0;
};

// The input sample as imu/data_raw, for inputs that are not a bag (CSV, traces).
inline sensor_msgs::Imu toImuMsg(const pdr_fusion::ImuSample& s, const ros::Time& stamp) {
  sensor_msgs::Imu m;
  m.header.stamp = stamp;
  m.header.frame_id = "imu_link";
  m.orientation_covariance[0] = -1.0;
  m.linear_acceleration.x = s.accel.x();
  m.linear_acceleration.y = s.accel.y();
  m.linear_acceleration.z = s.accel.z();
  if (s.gyro) {
    m.angular_velocity.x = s.gyro->x();
    m.angular_velocity.y = s.gyro->y();
    m.angular_velocity.z = s.gyro->z();
  } else {
    m.angular_velocity_covariance[0] = -1.0;
  }
  return m;
}

}  // namespace offline_tool
}  // namespace pdr_localization
