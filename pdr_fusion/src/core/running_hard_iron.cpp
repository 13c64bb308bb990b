#include "pdr_fusion/running_hard_iron.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace pdr_fusion {

RunningHardIron::RunningHardIron(const RunningHardIronConfig& config) : config_(config) {
  validate(config_);
}

void RunningHardIron::reset() { *this = RunningHardIron(config_); }

bool RunningHardIron::add(double t, const Eigen::Quaterniond& orientation,
                          const Eigen::Vector3d& field) {
  if (!have_t_) {
    have_t_ = true;
    last_t_ = last_solve_t_ = t;
  } else if (t > last_t_) {
    equations_.scale(std::exp(-(t - last_t_) / config_.forgetting_time));
    last_t_ = t;
  }
  equations_.add(orientation, field);
  if (last_t_ - last_solve_t_ < config_.solve_interval) return false;
  last_solve_t_ = last_t_;
  solve();
  return true;
}

void RunningHardIron::solve() {
  ++solves_;
  const double w = equations_.weight();
  if (!(w >= static_cast<double>(HardIronFit::kMinSamples))) return;
  Eigen::Matrix3d s;
  Eigen::Vector3d g;
  equations_.reduced(&s, &g);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(s);
  if (eig.info() != Eigen::Success) return;
  const Eigen::Matrix3d& v = eig.eigenvectors();
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  int estimated = 0;
  for (int i = 0; i < 3; ++i) {
    const double e = eig.eigenvalues()(i) / w;
    excitation_(i) = e;
    // The directions decouple (v are S's eigenvectors): v^T h = v^T g / lambda for an excited
    // one; the component already held for the others.
    const double c = e >= config_.min_excitation ? v.col(i).dot(g) / eig.eigenvalues()(i)
                                                 : v.col(i).dot(offset_);
    estimated += e >= config_.min_excitation;
    h += c * v.col(i);
  }
  directions_ = v;
  estimated_ = estimated;
  if (!h.allFinite()) return;
  offset_ = h;
  world_field_ = equations_.worldField(h);
  known_ = known_ || estimated > 0;
}

}  // namespace pdr_fusion
