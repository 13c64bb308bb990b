#include "pdr_fusion/running_hard_iron.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace pdr_fusion {

RunningHardIron::RunningHardIron(const RunningHardIronConfig& config,
                                 const std::optional<Eigen::Vector3d>& prior)
    : config_(config), prior_(prior) {
  validate(config_);
  if (prior_ && !prior_->allFinite()) throw ConfigError("hard-iron prior offset is not finite");
  if (prior_) {
    offset_ = *prior_;
    known_ = true;
  }
}

void RunningHardIron::reset() { *this = RunningHardIron(config_, prior_); }

bool RunningHardIron::add(double t, const Eigen::Quaterniond& orientation,
                          const Eigen::Vector3d& field) {
  if (!have_t_) {
    have_t_ = true;
    first_t_ = last_t_ = last_solve_t_ = t;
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
  // The prior's weight: prior_time seconds of samples at the rate seen so far.
  const double span = last_t_ - first_t_;
  const double p = prior_ && span > 0.0
                       ? config_.prior_time * static_cast<double>(equations_.samples() - 1) / span
                       : 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  int estimated = 0;
  for (int i = 0; i < 3; ++i) {
    const double e = eig.eigenvalues()(i) / w;
    excitation_(i) = e;
    // The directions decouple (v are S's eigenvectors, the prior's information p I shares
    // them): v^T h = (v^T g + p v^T h0) / (lambda + p) for an excited one; the component
    // already held for the others.
    const double c = e >= config_.min_excitation
                         ? (v.col(i).dot(g) + (p > 0.0 ? p * v.col(i).dot(*prior_) : 0.0)) /
                               (eig.eigenvalues()(i) + p)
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
