// A magnetometer's hard-iron offset fitted from a recording's own samples and their orientation,
// ROS-free. The offset h is a constant field of the device itself (its speaker, battery, case),
// in the device frame: the sensor reads m = R^T B + h, R the device's orientation, B the field
// in the world (constant over a walk, disturbances aside). So R m = B + R h at every sample:
// linear least squares in (B, h), no heading needed (R's yaw may drift with the gyro: B is then
// the field in that frame, and h is unchanged as long as the drift is slow).
// Only what the rotations excite is seen: a phone held flat turns about its z axis alone, so the
// offset along z cannot be told from B's vertical part. A small ridge on h keeps such components
// at 0 instead of letting them take any value (ridge_fraction of the mean diagonal of the normal
// equations; the excited components move by that fraction at most).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>

namespace pdr_fusion {

class HardIronFit {
 public:
  static constexpr std::size_t kMinSamples = 100;
  explicit HardIronFit(double ridge_fraction = 1e-6) : ridge_fraction_(ridge_fraction) {}

  // One sample: the device's orientation (device to world) and the field it measured (any unit;
  // the offset comes out in the same one).
  void add(const Eigen::Quaterniond& orientation, const Eigen::Vector3d& field);
  std::size_t samples() const { return n_; }

  // The offset (device frame) and the world field; false with fewer than kMinSamples samples.
  bool solve(Eigen::Vector3d* offset, Eigen::Vector3d* world_field) const;

 private:
  double ridge_fraction_;
  std::size_t n_ = 0;
  Eigen::Matrix<double, 6, 6> normal_ = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs_ = Eigen::Matrix<double, 6, 1>::Zero();
};

}  // namespace pdr_fusion
