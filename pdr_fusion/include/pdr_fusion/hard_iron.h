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
// HardIronEquations holds the normal equations (shared with RunningHardIron, running_hard_iron.h,
// which forgets old samples and solves as it goes); HardIronFit solves them once, over every
// sample.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>

namespace pdr_fusion {

// The normal equations of R m = B + R h in x = (B, h): N = sum w J^T J, r = sum w J^T R m with
// J = [I R]. Their structure: N_BB = N_hh = W I (W = sum w), N_Bh = sum w R; eliminating B
// leaves h's information S = W I - N_Bh^T N_Bh / W = W (I - Rbar^T Rbar), Rbar the weighted
// mean of the orientation matrices: along a device axis v, v^T S v / W = 1 - |Rbar v|^2, 0 when
// v pointed the same way in the world at every sample, 1 when its directions average to zero.
class HardIronEquations {
 public:
  // One sample with weight 1: orientation (device to world), field measured (any unit).
  void add(const Eigen::Quaterniond& orientation, const Eigen::Vector3d& field);
  // Every sample's weight times `factor` (forgetting: factor in (0, 1]).
  void scale(double factor);
  // The world frame turned by `yaw` [rad] about its z axis (the orientations' heading moved by
  // it): B becomes Rz(yaw) B, h is unchanged. Exact: the sums are rotated.
  void turnWorld(double yaw);
  void clear();

  std::size_t samples() const { return n_; }       // added since clear(), whatever their weight
  double weight() const { return normal_(0, 0); }  // W

  // The full system with a ridge of ridge_fraction * W on h's diagonal (ridge_fraction times the
  // mean diagonal of N), solved as one 6 x 6 system; false when the solution is not finite.
  bool solveWithRidge(double ridge_fraction, Eigen::Vector3d* offset,
                      Eigen::Vector3d* world_field) const;
  // B eliminated: S h = g (S as above, g = r_h - N_Bh^T r_B / W). Needs weight() > 0.
  void reduced(Eigen::Matrix3d* s, Eigen::Vector3d* g) const;
  // B's least-squares value for a given h: (r_B - N_Bh h) / W. Needs weight() > 0.
  Eigen::Vector3d worldField(const Eigen::Vector3d& offset) const;

 private:
  std::size_t n_ = 0;
  Eigen::Matrix<double, 6, 6> normal_ = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs_ = Eigen::Matrix<double, 6, 1>::Zero();
};

class HardIronFit {
 public:
  static constexpr std::size_t kMinSamples = 100;
  explicit HardIronFit(double ridge_fraction = 1e-6) : ridge_fraction_(ridge_fraction) {}

  // One sample: the device's orientation (device to world) and the field it measured (any unit;
  // the offset comes out in the same one).
  void add(const Eigen::Quaterniond& orientation, const Eigen::Vector3d& field) {
    equations_.add(orientation, field);
  }
  std::size_t samples() const { return equations_.samples(); }

  // The offset (device frame) and the world field; false with fewer than kMinSamples samples.
  bool solve(Eigen::Vector3d* offset, Eigen::Vector3d* world_field) const;

 private:
  double ridge_fraction_;
  HardIronEquations equations_;
};

}  // namespace pdr_fusion
