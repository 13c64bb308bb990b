// rviz_markers: what pdr.rviz shows besides the standard displays.
//   pdr/steps + pdr/pose -> pdr/step_markers (visualization_msgs/MarkerArray): a dot at each step's
//     estimated position with its length as text ("0.72 m"), in the pose's frame; at most
//     ~max_markers steps are kept (the oldest are deleted), 0 = all. A step stamped before the
//     previous one (a bag that loops) deletes every marker first: the new pass starts afresh.
//   imu/data -> pdr/imu_tilt (geometry_msgs/PoseStamped in ~base_frame): the IMU's roll and pitch
//     (yaw removed: the device's own yaw is not the map's), drawn as axes on the walker.
// Header stamps only; works with use_sim_time over a replayed bag.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <pdr_msgs/Step.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <deque>

#include "pdr_driver/ros/params.h"

namespace {

class RvizMarkers {
 public:
  RvizMarkers(ros::NodeHandle nh, ros::NodeHandle pnh) {
    max_markers_ = pdr_driver::param(pnh, "max_markers", 500);
    base_frame_ = pdr_driver::param<std::string>(pnh, "base_frame", "base_link");
    if (max_markers_ < 0) {
      throw std::invalid_argument("parameter ~max_markers = " + std::to_string(max_markers_) +
                                  ": must be >= 0 (0 = keep all)");
    }
    markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("pdr/step_markers", 10, true);
    tilt_pub_ = nh.advertise<geometry_msgs::PoseStamped>("pdr/imu_tilt", 10);
    step_sub_ = nh.subscribe("pdr/steps", 100, &RvizMarkers::onStep, this);
    pose_sub_ = nh.subscribe("pdr/pose", 10, &RvizMarkers::onPose, this);
    imu_sub_ = nh.subscribe("imu/data", 10, &RvizMarkers::onImu, this);
  }

 private:
  void onPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m) {
    // The filter publishes its pose after the step that moved it: mark the steps waiting for it.
    while (!pending_.empty() && pending_.front().event.header.stamp <= m->header.stamp) {
      mark(pending_.front(), *m);
      pending_.pop_front();
    }
  }

  void onStep(const pdr_msgs::Step::ConstPtr& s) {
    if (!last_step_.isZero() && s->event.header.stamp < last_step_) restart();
    last_step_ = s->event.header.stamp;
    pending_.push_back(*s);
    if (pending_.size() > 100) pending_.pop_front();  // no filter running: do not grow
  }

  // Time went back: the old pass's markers and waiting steps go.
  void restart() {
    pending_.clear();
    next_id_ = 0;
    visualization_msgs::MarkerArray out;
    out.markers.resize(1);
    out.markers[0].action = visualization_msgs::Marker::DELETEALL;
    markers_pub_.publish(out);
  }

  void mark(const pdr_msgs::Step& s, const geometry_msgs::PoseWithCovarianceStamped& pose) {
    visualization_msgs::MarkerArray out;
    const int id = next_id_++;
    visualization_msgs::Marker dot;
    dot.header = pose.header;
    dot.ns = "steps";
    dot.id = id;
    dot.type = visualization_msgs::Marker::SPHERE;
    dot.action = visualization_msgs::Marker::ADD;
    dot.pose.position = pose.pose.pose.position;
    dot.pose.orientation.w = 1.0;
    dot.scale.x = dot.scale.y = dot.scale.z = 0.15;
    dot.color.r = 1.0f;
    dot.color.g = 0.55f;
    dot.color.a = 1.0f;
    visualization_msgs::Marker text = dot;
    text.ns = "step_lengths";
    text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    text.pose.position.z += 0.35;
    text.scale.z = 0.25;
    text.color.r = text.color.g = text.color.b = 0.1f;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f m", s.length);
    text.text = buf;
    out.markers.push_back(dot);
    out.markers.push_back(text);
    if (max_markers_ > 0 && id >= max_markers_) {
      for (const char* ns : {"steps", "step_lengths"}) {
        visualization_msgs::Marker del;
        del.header = pose.header;
        del.ns = ns;
        del.id = id - max_markers_;
        del.action = visualization_msgs::Marker::DELETE;
        out.markers.push_back(del);
      }
    }
    markers_pub_.publish(out);
  }

  void onImu(const sensor_msgs::Imu::ConstPtr& m) {
    const Eigen::Quaterniond q(m->orientation.w, m->orientation.x, m->orientation.y,
                               m->orientation.z);
    if (q.norm() < 0.5) return;  // no orientation in this message
    // Remove the yaw: q = Rz(yaw) * tilt, so tilt = Rz(-yaw) * q.
    const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
    const double yaw = std::atan2(r(1, 0), r(0, 0));
    const Eigen::Quaterniond tilt =
        Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()) * q.normalized();
    geometry_msgs::PoseStamped p;
    p.header.stamp = m->header.stamp;
    p.header.frame_id = base_frame_;
    p.pose.orientation.w = tilt.w();
    p.pose.orientation.x = tilt.x();
    p.pose.orientation.y = tilt.y();
    p.pose.orientation.z = tilt.z();
    tilt_pub_.publish(p);
  }

  int max_markers_ = 500;
  std::string base_frame_;
  int next_id_ = 0;
  ros::Time last_step_;  // stamp of the newest step
  std::deque<pdr_msgs::Step> pending_;
  ros::Publisher markers_pub_, tilt_pub_;
  ros::Subscriber step_sub_, pose_sub_, imu_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "rviz_markers");
  // The handles outlive the try: the last one's destruction shuts roscpp down, after which
  // ROS_FATAL prints nothing.
  ros::NodeHandle nh, pnh("~");
  try {
    RvizMarkers node{nh, pnh};
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("rviz_markers: %s", e.what());
    return 1;
  }
  return 0;
}
