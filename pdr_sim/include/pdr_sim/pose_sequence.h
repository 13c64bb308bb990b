// A sensor held still in a sequence of orientations and turned smoothly between them: the
// multi-position static calibration procedure (paper section 2.3). The body and the sensor are
// the same frame here. ROS-free.
#pragma once

#include <vector>

#include "pdr_sim/scenario.h"
#include "pdr_sim/trajectory.h"

namespace pdr_sim {

class PoseSequence : public Trajectory {
 public:
  explicit PoseSequence(const Scenario& scenario);

  double duration() const override { return duration_; }
  Pose bodyPose(double t) const override { return sensorPose(t); }
  Pose sensorPose(double t) const override;

  // [start, end] times of each still interval.
  const std::vector<std::pair<double, double>>& stillIntervals() const { return still_; }

 private:
  std::vector<Eigen::Quaterniond> orientations_;
  std::vector<std::pair<double, double>> still_;
  double move_ = 0.0;
  double duration_ = 0.0;
};

}  // namespace pdr_sim
