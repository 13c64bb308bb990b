#include "pdr_launch/ros/report_bag_reader.h"

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <pdr_msgs/Step.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Float64.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <set>

#include "pdr_driver/ros/bag_input.h"
#include "pdr_localization/ros/conversions.h"

namespace pdr_launch {
namespace {

const char* const kSuffixes[] = {
    "imu/data",         "pdr/steps", "pdr/pose", "pdr/odom", "pdr/forward_velocity",
    "pdr/moving_index", "map"};

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

// "/alice/pdr/steps" -> "/alice"; "/pdr/steps" or "pdr/steps" -> "".
bool splitTopic(const std::string& topic, std::string& ns, std::string& suffix) {
  for (const char* s : kSuffixes) {
    const std::string want = s;
    if (topic.size() < want.size() || topic.compare(topic.size() - want.size(), want.size(), want))
      continue;
    const std::string head = topic.substr(0, topic.size() - want.size());
    if (!head.empty() && head.back() != '/') continue;
    ns = head.empty() || head == "/" ? "" : head.substr(0, head.size() - 1);
    if (!ns.empty() && ns.front() != '/') ns = "/" + ns;
    suffix = want;
    return true;
  }
  return false;
}

}  // namespace

ReportData readReportBag(const std::string& path, const std::string& ns_wanted) {
  rosbag::Bag bag;
  try {
    pdr_driver::openBagForReading(bag, path);
  } catch (const pdr_driver::BagReadError& e) {
    throw ReportInputError(e.what());
  }
  std::string ns = ns_wanted;
  if (!ns.empty() && ns.front() != '/') ns = "/" + ns;
  while (ns.size() > 1 && ns.back() == '/') ns.pop_back();
  if (ns == "/") ns.clear();

  rosbag::View all(bag);
  std::set<std::string> namespaces;
  for (const rosbag::ConnectionInfo* c : all.getConnections()) {
    std::string n, s;
    if (splitTopic(c->topic, n, s) && s != "map") namespaces.insert(n);
  }
  if (namespaces.empty()) {
    throw ReportInputError(path +
                           ": none of imu/data, pdr/steps, pdr/pose, pdr/odom, "
                           "pdr/forward_velocity in the bag (is it a result bag?)");
  }
  if (ns_wanted.empty() && namespaces.size() > 1) {
    std::string list;
    for (const std::string& n : namespaces)
      list += (list.empty() ? "" : ", ") + (n.empty() ? "/" : n);
    throw ReportInputError(path + ": several walkers in the bag (" + list +
                           "): choose one with --ns");
  }
  if (ns_wanted.empty()) ns = *namespaces.begin();
  if (!namespaces.count(ns)) {
    throw ReportInputError(path + ": no walker under the namespace '" + ns_wanted + "'");
  }

  ReportData d;
  d.source = path;
  std::map<std::string, std::size_t> skipped;  // topic -> messages of an unexpected type
  pdr_driver::BagMessageReader reader(path);   // a damaged message: BagReadError naming it
  for (const rosbag::MessageInstance& m : all) {
    std::string n, suffix;
    if (!splitTopic(m.getTopic(), n, suffix)) continue;
    if (suffix == "map") {
      if (auto g = reader.as<nav_msgs::OccupancyGrid>(m)) {
        d.map = pdr_localization::ros_conv::fromMsg(*g);
      }
      continue;
    }
    if (n != ns) continue;
    bool used = false;
    if (suffix == "imu/data") {
      if (auto imu = reader.as<sensor_msgs::Imu>(m)) {
        const auto& o = imu->orientation;
        const Eigen::Quaterniond q(o.w, o.x, o.y, o.z);
        const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
        // ZYX Euler angles of body -> ENU world.
        d.attitude.push_back({imu->header.stamp.toSec(), std::atan2(r(2, 1), r(2, 2)),
                              std::asin(std::clamp(-r(2, 0), -1.0, 1.0))});
        used = true;
      }
    } else if (suffix == "pdr/steps") {
      if (auto s = reader.as<pdr_msgs::Step>(m)) {
        d.steps.push_back({s->event.header.stamp.toSec(), s->length, s->event.frequency,
                           s->event.strength, s->event.heading, s->event.heading_valid != 0});
        used = true;
      }
    } else if (suffix == "pdr/pose") {
      if (auto p = reader.as<geometry_msgs::PoseWithCovarianceStamped>(m)) {
        d.poses.push_back({p->header.stamp.toSec(),
                           {p->pose.pose.position.x, p->pose.pose.position.y},
                           yawOf(p->pose.pose.orientation),
                           p->pose.covariance[0],
                           p->pose.covariance[7]});
        used = true;
      }
    } else if (suffix == "pdr/odom") {
      if (auto o = reader.as<nav_msgs::Odometry>(m)) {
        d.odometry.push_back({o->header.stamp.toSec(),
                              {o->pose.pose.position.x, o->pose.pose.position.y},
                              yawOf(o->pose.pose.orientation)});
        used = true;
      }
    } else if (auto v = reader.as<std_msgs::Float64>(m)) {
      (suffix == "pdr/forward_velocity" ? d.forward_velocity : d.moving_index)
          .push_back({m.getTime().toSec(), v->data});
      used = true;
    }
    if (!used) ++skipped[m.getTopic() + " (" + m.getDataType() + ")"];
  }
  for (const auto& [topic, count] : skipped) {
    d.notes.push_back(std::to_string(count) + " messages on " + topic +
                      " skipped: not the type the report reads");
  }
  return d;
}

}  // namespace pdr_launch
