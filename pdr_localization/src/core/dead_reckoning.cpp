#include "pdr_localization/dead_reckoning.h"

#include <cmath>

namespace pdr_localization {

void DeadReckoning::update(double length, double length_variance, double heading,
                           double heading_variance) {
  const double c = std::cos(heading), s = std::sin(heading);
  x_ += length * c;
  y_ += length * s;
  Eigen::Matrix2d j;
  j << c, -length * s, s, length * c;
  const Eigen::Vector2d var(std::fmax(length_variance, 0.0), std::fmax(heading_variance, 0.0));
  covariance_ += j * var.asDiagonal() * j.transpose();
  heading_ = heading;
  distance_ += std::fabs(length);
  ++steps_;
}

void DeadReckoning::reset(double x, double y) {
  x_ = x;
  y_ = y;
  heading_ = 0.0;
  distance_ = 0.0;
  steps_ = 0;
  covariance_.setZero();
}

}  // namespace pdr_localization
