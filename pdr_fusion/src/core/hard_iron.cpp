#include "pdr_fusion/hard_iron.h"

#include <Eigen/Cholesky>

namespace pdr_fusion {

void HardIronEquations::add(const Eigen::Quaterniond& orientation, const Eigen::Vector3d& field) {
  // Residual B + R h - R m: Jacobian [I R] in (B, h).
  const Eigen::Matrix3d r = orientation.normalized().toRotationMatrix();
  Eigen::Matrix<double, 3, 6> j;
  j << Eigen::Matrix3d::Identity(), r;
  normal_ += j.transpose() * j;
  rhs_ += j.transpose() * (r * field);
  ++n_;
}

void HardIronEquations::scale(double factor) {
  normal_ *= factor;
  rhs_ *= factor;
}

void HardIronEquations::turnWorld(double yaw) {
  // B' = T B (T = Rz(yaw)): J' = [I, T R] = J diag(T^T, I) with x' = diag(T, I) x, so
  // N' = D N D^T, r' = D r, D = diag(T, I): N_BB = W I is unchanged by it (and left exact).
  const Eigen::Matrix3d t = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  normal_.topRightCorner<3, 3>() = t * normal_.topRightCorner<3, 3>().eval();
  normal_.bottomLeftCorner<3, 3>() = normal_.topRightCorner<3, 3>().transpose();
  rhs_.head<3>() = t * rhs_.head<3>().eval();
}

void HardIronEquations::clear() { *this = HardIronEquations(); }

bool HardIronEquations::solveWithRidge(double ridge_fraction, Eigen::Vector3d* offset,
                                       Eigen::Vector3d* world_field) const {
  Eigen::Matrix<double, 6, 6> a = normal_;
  const double ridge = ridge_fraction * a.trace() / 6.0;
  for (int i = 3; i < 6; ++i) a(i, i) += ridge;
  const Eigen::Matrix<double, 6, 1> x = a.ldlt().solve(rhs_);
  if (!x.allFinite()) return false;
  if (world_field) *world_field = x.head<3>();
  if (offset) *offset = x.tail<3>();
  return true;
}

void HardIronEquations::reduced(Eigen::Matrix3d* s, Eigen::Vector3d* g) const {
  const double w = weight();
  const Eigen::Matrix3d n_bh = normal_.topRightCorner<3, 3>();
  *s = normal_.bottomRightCorner<3, 3>() - n_bh.transpose() * n_bh / w;
  *g = rhs_.tail<3>() - n_bh.transpose() * rhs_.head<3>() / w;
}

Eigen::Vector3d HardIronEquations::worldField(const Eigen::Vector3d& offset) const {
  return (rhs_.head<3>() - normal_.topRightCorner<3, 3>() * offset) / weight();
}

bool HardIronFit::solve(Eigen::Vector3d* offset, Eigen::Vector3d* world_field) const {
  if (samples() < kMinSamples) return false;
  return equations_.solveWithRidge(ridge_fraction_, offset, world_field);
}

}  // namespace pdr_fusion
