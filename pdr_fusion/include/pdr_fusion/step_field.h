// The horizontal magnetic field's direction over a step, for a map-based filter that takes the
// field as a weak observation of its heading offset (pdr_localization's mag_observation).
//
// Each sample adds the unit vector of the field's horizontal part in the world frame of the
// orientation (body to ENU; its yaw is the heading source's, so the direction is in the steps'
// heading frame, whatever that frame is). A step's field yaw is the direction of the mean of
// those unit vectors over the step's own samples, t in (t_end - period, t_end]: a circular mean,
// so that one sample near a steel pillar weighs no more than any other. The running sums are kept
// for `horizon` seconds, enough for the steps a detector holds at a bout's start and emits later.
// ROS-free. Units: T or any unit (only the direction is used), s, rad.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>

#include "pdr_fusion/sliding_window.h"

namespace pdr_fusion {

class StepField {
 public:
  explicit StepField(double horizon = 30.0) : horizon_(horizon) {}

  // One sample at time t (non-decreasing between resets). A field with no horizontal part (or a
  // non-finite one) adds nothing.
  void add(double t, const Eigen::Quaterniond& body_to_world, const Eigen::Vector3d& field_body);
  // The yaw [rad] of the mean horizontal field direction over the samples with t in
  // (t_begin, t_end]; NaN when there are none, or when t_begin is older than the horizon kept.
  double yawBetween(double t_begin, double t_end) const;
  void reset();

 private:
  struct Entry {
    double t;
    double sum_x, sum_y;  // of the unit vectors up to and including this sample
  };
  // The running sum over the samples with time <= t; false when it is no longer known (t before
  // the last entry dropped from the horizon).
  bool sumAt(double t, double* sum_x, double* sum_y) const;

  double horizon_;
  SlidingWindow<Entry> sums_;
  double sum_x_ = 0.0, sum_y_ = 0.0;
  // The last entry dropped from the horizon (its time -inf while none was dropped: every
  // earlier sum is then 0).
  Entry dropped_{-std::numeric_limits<double>::infinity(), 0.0, 0.0};
};

}  // namespace pdr_fusion
