#include "pdr_sim/pose_sequence.h"

#include <algorithm>
#include <stdexcept>

namespace pdr_sim {

PoseSequence::PoseSequence(const Scenario& scenario) : move_(scenario.move) {
  const std::string problem = validate(scenario);
  if (!problem.empty()) throw std::invalid_argument("scenario '" + scenario.name + "': " + problem);
  if (scenario.poses.empty()) {
    throw std::invalid_argument("scenario '" + scenario.name + "': a pose sequence needs poses");
  }
  double t = 0.0;
  for (size_t i = 0; i < scenario.poses.size(); ++i) {
    const StaticPose& p = scenario.poses[i];
    orientations_.push_back(fromYawPitchRoll(p.yaw, p.pitch, p.roll));
    const double hold = i == 0 ? std::max(scenario.hold, scenario.still_before) : scenario.hold;
    still_.emplace_back(t, t + hold);
    t += hold + (i + 1 < scenario.poses.size() ? move_ : 0.0);
  }
  duration_ = t;
}

Pose PoseSequence::sensorPose(double t) const {
  Pose pose;
  for (size_t i = 0; i < still_.size(); ++i) {
    if (t <= still_[i].second || i + 1 == still_.size()) {
      pose.orientation = orientations_[i];
      return pose;
    }
    if (t < still_[i + 1].first) {
      const double u = smootherStep((t - still_[i].second) / move_);
      pose.orientation = orientations_[i].slerp(u, orientations_[i + 1]);
      return pose;
    }
  }
  pose.orientation = orientations_.back();
  return pose;
}

}  // namespace pdr_sim
