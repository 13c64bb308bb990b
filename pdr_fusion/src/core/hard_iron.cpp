#include "pdr_fusion/hard_iron.h"

#include <Eigen/Cholesky>

namespace pdr_fusion {

void HardIronFit::add(const Eigen::Quaterniond& orientation, const Eigen::Vector3d& field) {
  // Residual B + R h - R m: Jacobian [I R] in (B, h).
  const Eigen::Matrix3d r = orientation.normalized().toRotationMatrix();
  Eigen::Matrix<double, 3, 6> j;
  j << Eigen::Matrix3d::Identity(), r;
  normal_ += j.transpose() * j;
  rhs_ += j.transpose() * (r * field);
  ++n_;
}

bool HardIronFit::solve(Eigen::Vector3d* offset, Eigen::Vector3d* world_field) const {
  if (n_ < kMinSamples) return false;
  Eigen::Matrix<double, 6, 6> a = normal_;
  const double ridge = ridge_fraction_ * a.trace() / 6.0;
  for (int i = 3; i < 6; ++i) a(i, i) += ridge;
  const Eigen::Matrix<double, 6, 1> x = a.ldlt().solve(rhs_);
  if (!x.allFinite()) return false;
  if (world_field) *world_field = x.head<3>();
  if (offset) *offset = x.tail<3>();
  return true;
}

}  // namespace pdr_fusion
