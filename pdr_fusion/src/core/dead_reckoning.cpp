#include "pdr_fusion/dead_reckoning.h"

#include <cmath>

namespace pdr_fusion {

DeadReckoning::DeadReckoning(double x0, double y0) {
  pose_.x = x0;
  pose_.y = y0;
}

const DeadReckoningPose& DeadReckoning::addStep(double t, double length, double length_variance,
                                                double heading, double heading_variance) {
  const Eigen::Vector2d along(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d across(-along.y(), along.x());
  pose_.t = t;
  pose_.x += length * along.x();
  pose_.y += length * along.y();
  pose_.yaw = heading;
  pose_.covariance += length_variance * along * along.transpose() +
                      length * length * heading_variance * across * across.transpose();
  pose_.yaw_variance = heading_variance;
  return pose_;
}

}  // namespace pdr_fusion
