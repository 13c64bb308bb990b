// The paper's sensor error model of one sensor triad (Lai et al. 2015, eq. 1-3):
//
//   y = K T u + b
//
// u: the physical quantity in SI units along the body's orthogonal axes (m/s^2 or rad/s),
// y: what the sensor outputs, in its own units (counts, g, deg/s, ... whatever it gives),
// K = diag(kx, ky, kz): scale factors [y units per SI unit],
// T = [[1, 0, 0], [az, 1, 0], [-ay, ax, 1]]: non-orthogonality, small angles [rad],
// b: bias [y units].
// ROS-free.
#pragma once

#include <Eigen/Core>

namespace pdr_fusion {

struct SensorErrorModel {
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();             // kx, ky, kz
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();              // bx, by, bz [y units]
  Eigen::Vector3d nonorthogonality = Eigen::Vector3d::Zero();  // alpha_x, alpha_y, alpha_z [rad]

  // The identity model: y = u.
  static SensorErrorModel identity() { return SensorErrorModel{}; }

  // T of eq. 3.
  Eigen::Matrix3d misalignmentMatrix() const;
  // K T, the linear part of the model.
  Eigen::Matrix3d linearPart() const;

  // y = K T u + b: what the sensor reports for the true quantity u.
  Eigen::Vector3d distort(const Eigen::Vector3d& u) const;
  // u = T^-1 K^-1 (y - b): the calibrated quantity for a raw reading y.
  Eigen::Vector3d correct(const Eigen::Vector3d& y) const;

  // True when every parameter is finite and every scale factor non-zero (K T invertible).
  bool isValid() const;
};

}  // namespace pdr_fusion
