#include "pdr_launch/step_markers.h"

#include <algorithm>
#include <cstdio>
#include <utility>
#include <vector>

namespace pdr_launch {

namespace {

const char* const kDotsNs = "steps";
const char* const kLabelsNs = "step_lengths";

visualization_msgs::Marker deleteMarker(const std::string& ns, long id, const std::string& frame,
                                        double stamp) {
  visualization_msgs::Marker m;
  // In the trail's frame, so that rviz handles it in order with the markers it adds (one without
  // a frame fails its tf filter and is handled at once, before the adds still queued).
  m.header.frame_id = frame;
  m.header.stamp.fromSec(stamp);
  m.ns = ns;
  m.id = static_cast<int>(id);
  m.action = visualization_msgs::Marker::DELETE;
  return m;
}

visualization_msgs::Marker label(const StepMark& s) {
  visualization_msgs::Marker text;
  text.header.stamp.fromSec(s.pose.stamp);
  text.header.frame_id = s.pose.frame;
  text.ns = kLabelsNs;
  text.id = static_cast<int>(s.id);
  text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  text.action = visualization_msgs::Marker::ADD;
  text.pose.position.x = s.pose.x;
  text.pose.position.y = s.pose.y;
  text.pose.position.z = s.pose.z + 0.35;
  text.pose.orientation.w = 1.0;
  text.scale.z = 0.25;
  text.color.r = text.color.g = text.color.b = 0.1f;
  text.color.a = 1.0f;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", s.length);
  text.text = buf;
  return text;
}

}  // namespace

visualization_msgs::MarkerArray StepMarkers::update(const std::deque<StepMark>& marks) {
  visualization_msgs::MarkerArray out;
  if (!cleared_) {
    out.markers.emplace_back();
    out.markers.back().action = visualization_msgs::Marker::DELETEALL;
    cleared_ = true;
  }
  // The dots: one list per frame, in the order the frames first come.
  std::vector<visualization_msgs::Marker> lists;
  for (const StepMark& s : marks) {
    auto it = std::find_if(lists.begin(), lists.end(), [&](const visualization_msgs::Marker& m) {
      return m.header.frame_id == s.pose.frame;
    });
    if (it == lists.end()) {
      visualization_msgs::Marker dots;
      dots.header.frame_id = s.pose.frame;
      dots.ns = kDotsNs;
      dots.id = static_cast<int>(lists.size());
      dots.type = visualization_msgs::Marker::SPHERE_LIST;
      dots.action = visualization_msgs::Marker::ADD;
      dots.pose.orientation.w = 1.0;
      dots.scale.x = dots.scale.y = dots.scale.z = 0.15;
      dots.color.r = 1.0f;
      dots.color.g = 0.55f;
      dots.color.a = 1.0f;
      dots.points.reserve(marks.size());
      lists.push_back(std::move(dots));
      it = lists.end() - 1;
    }
    it->header.stamp.fromSec(s.pose.stamp);  // the newest step's in this frame
    geometry_msgs::Point p;
    p.x = s.pose.x;
    p.y = s.pose.y;
    p.z = s.pose.z;
    it->points.push_back(p);
  }
  const std::string frame = marks.empty() ? std::string() : marks.back().pose.frame;
  const double stamp = marks.empty() ? 0.0 : marks.back().pose.stamp;
  for (std::size_t id = lists.size(); id < dot_lists_; ++id) {
    out.markers.push_back(deleteMarker(kDotsNs, static_cast<long>(id), frame, stamp));
  }
  dot_lists_ = lists.size();
  for (auto& l : lists) out.markers.push_back(std::move(l));

  // The labels: delete those whose step left the trail, add the new ones and the newest few.
  const long first = marks.empty() ? next_label_ : marks.front().id;
  const long end = marks.empty() ? next_label_ : marks.back().id + 1;
  if (labels_sent_) {
    for (long id = first_live_label_; id < std::min(first, next_label_); ++id) {
      out.markers.push_back(deleteMarker(kLabelsNs, id, frame, stamp));
    }
  }
  const long latched =
      end - static_cast<long>(std::min<std::size_t>(latched_labels_, marks.size()));
  const long from = labels_sent_ ? std::max(first, std::min(next_label_, latched)) : first;
  for (const StepMark& s : marks) {
    if (s.id >= from) out.markers.push_back(label(s));
  }
  labels_sent_ = true;
  first_live_label_ = first;
  next_label_ = end;
  return out;
}

visualization_msgs::MarkerArray StepMarkers::clear() {
  visualization_msgs::MarkerArray out;
  out.markers.emplace_back();
  out.markers.back().action = visualization_msgs::Marker::DELETEALL;
  cleared_ = true;
  labels_sent_ = false;
  dot_lists_ = 0;
  return out;
}

}  // namespace pdr_launch
