// Step-and-heading dead reckoning in the ENU plane: each step moves the walker by its length
// along its heading. Position covariance grows per step by the length variance along the step
// and by length^2 * heading variance across it (first order). ROS-free; SI units.
#pragma once

#include <Eigen/Core>

namespace pdr_fusion {

struct DeadReckoningPose {
  double t = 0.0;
  double x = 0.0, y = 0.0, yaw = 0.0;                    // [m], [rad]
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  // [m^2] of (x, y)
  double yaw_variance = 0.0;                             // [rad^2]
};

class DeadReckoning {
 public:
  DeadReckoning(double x0 = 0.0, double y0 = 0.0);
  const DeadReckoningPose& addStep(double t, double length, double length_variance, double heading,
                                   double heading_variance);
  const DeadReckoningPose& pose() const { return pose_; }

 private:
  DeadReckoningPose pose_;
};

}  // namespace pdr_fusion
