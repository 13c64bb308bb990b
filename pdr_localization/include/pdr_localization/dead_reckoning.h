// Dead reckoning from steps: x += L cos h, y += L sin h, with first-order covariance propagation.
// Units: metres, radians (heading in the heading source's frame, ENU yaw).
#pragma once

#include <Eigen/Core>

namespace pdr_localization {

class DeadReckoning {
 public:
  DeadReckoning() = default;
  DeadReckoning(double x, double y) : x_(x), y_(y) {}

  // P += J diag(var_L, var_h) J^T with J = d(x, y)/d(L, h) = [[cos h, -L sin h], [sin h, L cos h]].
  void update(double length, double length_variance, double heading, double heading_variance);
  void reset(double x = 0.0, double y = 0.0);

  double x() const { return x_; }
  double y() const { return y_; }
  double heading() const { return heading_; }    // of the last step [rad]
  double distance() const { return distance_; }  // [m] walked
  long steps() const { return steps_; }
  const Eigen::Matrix2d& covariance() const { return covariance_; }  // [m^2]

 private:
  double x_ = 0.0, y_ = 0.0, heading_ = 0.0, distance_ = 0.0;
  long steps_ = 0;
  Eigen::Matrix2d covariance_ = Eigen::Matrix2d::Zero();
};

}  // namespace pdr_localization
