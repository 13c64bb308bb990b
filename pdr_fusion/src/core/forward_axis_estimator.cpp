#include "pdr_fusion/forward_axis_estimator.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "pdr_fusion/config_error.h"

namespace pdr_fusion {
namespace {

// Principal axis (unit eigenvector of the largest eigenvalue) of a symmetric 3x3 matrix.
Eigen::Vector3d principalAxis(const Eigen::Matrix3d& m, double* largest = nullptr) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(m);
  if (largest) *largest = es.eigenvalues()(2);
  return es.eigenvectors().col(2).normalized();
}

Eigen::Vector3d horizontalUnit(const Eigen::Vector3d& a, const Eigen::Vector3d& up) {
  const Eigen::Vector3d h = a - a.dot(up) * up;
  const double n = h.norm();
  return n > 1e-6 * a.norm() && n > 0.0 ? Eigen::Vector3d(h / n) : Eigen::Vector3d::Zero();
}

}  // namespace

ForwardAxisEstimator::ForwardAxisEstimator(const ForwardAxisConfig& config) : config_(config) {
  validate(config);
  wc_ = 2.0 * M_PI * config.highpass_hz;
}

void ForwardAxisEstimator::clearWindow() {
  w_time_ = w_zz_ = w_vv_ = w_hh_ = w_zv_ = 0.0;
  w_hz_.setZero();
  w_hv_.setZero();
  w_up_.setZero();
  w_yaw_ = w_yaw_min_ = w_yaw_max_ = 0.0;
}

void ForwardAxisEstimator::restartFilters() {
  have_prev_ = false;
  since_restart_ = 0.0;
  hp_h_.setZero();
  vel_h_.setZero();
  hp_z_ = vel_z_ = disp_z_ = 0.0;
  clearWindow();
}

void ForwardAxisEstimator::reset() {
  restartFilters();
  n_ = 0;
  turn_windows_ = 0;
  time_ = 0.0;
  axes_.setZero();
  cz_sum_.setZero();
  cz_outer_.setZero();
  up_sum_.setZero();
  estimate_ = ForwardAxisEstimate();
}

void ForwardAxisEstimator::update(double dt, const Eigen::Vector3d& accel,
                                  const Eigen::Vector3d& up, double yaw_rate, bool walking) {
  const Eigen::Vector3d a = accel - config_.gravity * up;
  const double av = a.dot(up);
  const Eigen::Vector3d ah = a - av * up;
  if (!(dt > 0.0) || !have_prev_) {
    restartFilters();
    have_prev_ = true;
    prev_h_ = ah;
    prev_z_ = av;
    return;
  }
  // First-order high-pass and leaky integral (backward Euler), the same corner for all.
  const double k = 1.0 / (1.0 + wc_ * dt);
  hp_h_ = k * (hp_h_ + ah - prev_h_);
  hp_z_ = k * (hp_z_ + av - prev_z_);
  prev_h_ = ah;
  prev_z_ = av;
  vel_h_ = k * (vel_h_ + dt * hp_h_);
  vel_z_ = k * (vel_z_ + dt * hp_z_);
  disp_z_ = k * (disp_z_ + dt * vel_z_);
  since_restart_ += dt;
  // The filters' start transient: three time constants of the corner (5 % left).
  if (!walking || since_restart_ < 3.0 / wc_) {
    clearWindow();  // a window is walking throughout
    return;
  }
  w_yaw_ += dt * yaw_rate;
  w_yaw_min_ = std::min(w_yaw_min_, w_yaw_);
  w_yaw_max_ = std::max(w_yaw_max_, w_yaw_);
  w_time_ += dt;
  w_zz_ += dt * disp_z_ * disp_z_;
  w_vv_ += dt * vel_z_ * vel_z_;
  w_zv_ += dt * disp_z_ * vel_z_;
  w_hh_ += dt * vel_h_.squaredNorm();
  w_hz_ += dt * disp_z_ * vel_h_;
  w_hv_ += dt * vel_z_ * vel_h_;
  w_up_ += dt * up;
  if (w_time_ >= config_.window) closeWindow();
}

void ForwardAxisEstimator::closeWindow() {
  const double zv = w_zv_, vv = w_vv_, hh = w_hh_;
  const Eigen::Vector3d hv = w_hv_, up = w_up_;
  // The displacement's part orthogonal to the vertical velocity over the window (z - k v_z): the
  // leaky integrals are not exact quadratures (a phase of 90 - atan(f / corner) degrees), and
  // the sign rests on the part of the horizontal velocity in phase with the height alone.
  const double k = vv > 0.0 ? zv / vv : 0.0;
  const double zz = w_zz_ - k * zv;
  const Eigen::Vector3d hz = w_hz_ - k * w_hv_;
  const double time = w_time_;
  const bool turn = w_yaw_max_ - w_yaw_min_ > config_.turn_tolerance;
  clearWindow();
  if (turn) {
    ++turn_windows_;
    estimate_.turn_windows = turn_windows_;
    return;
  }
  if (!(zz > 0.0 && vv > 0.0 && hh > 0.0)) return;  // no motion: nothing to say
  const Eigen::Vector3d cz = hz / std::sqrt(hh * zz);
  const Eigen::Vector3d cv = hv / std::sqrt(hh * vv);
  const Eigen::Matrix3d s = cz * cz.transpose() + cv * cv.transpose();
  if (!(s.trace() > 0.0) || !s.allFinite()) return;
  const Eigen::Vector3d axis = principalAxis(s);
  ++n_;
  time_ += time;
  axes_ += axis * axis.transpose();
  cz_sum_ += cz;
  cz_outer_ += cz * cz.transpose();
  up_sum_ += up;
  refresh();
}

void ForwardAxisEstimator::refresh() {
  ForwardAxisEstimate e;
  e.windows = n_;
  e.turn_windows = turn_windows_;
  e.walking_time = time_;
  const double n = static_cast<double>(n_);
  double largest = 0.0;
  const Eigen::Vector3d u = principalAxis(axes_, &largest);
  const Eigen::Vector3d up = meanUp();
  if (n_ >= 2 && up.norm() > 0.0) {
    // Deviations of the windows' axes from the mean axis: sum sin^2 = n - largest eigenvalue.
    const double sin2 = std::max(0.0, n - largest);
    e.sigma = std::sqrt(sin2 / ((n - 1.0) * n));
    // Pendulum sign: p_i = -c_z,i . u should be positive along the forward direction.
    double mean_p = -u.dot(cz_sum_) / n;
    const double sign = mean_p >= 0.0 ? 1.0 : -1.0;
    mean_p = std::abs(mean_p);
    const double var_p = std::max(0.0, (u.dot(cz_outer_ * u) - n * mean_p * mean_p) / (n - 1.0));
    // The spread floored at 0.05: a window holds three or four step cycles, over which a
    // correlation coefficient is not resolved better than a few hundredths (the windows' edges
    // alone leave that much), so a mean correlation of that order is no sign, however alike the
    // windows are (a noise-free motion without the pendulum's phase has exactly that).
    e.sign_score = mean_p / (std::max(std::sqrt(var_p), 0.05) / std::sqrt(n));
    e.axis = horizontalUnit(sign * u, up);
    e.known = n_ >= static_cast<std::uint64_t>(config_.min_windows) &&
              e.sigma <= config_.max_sigma && e.sign_score >= config_.min_sign_score &&
              e.axis.norm() > 0.0;
  }
  estimate_ = e;
}

std::optional<Eigen::Vector3d> ForwardAxisEstimator::axis() const {
  if (!estimate_.known) return std::nullopt;
  return estimate_.axis;
}

Eigen::Vector3d ForwardAxisEstimator::meanUp() const {
  const double n = up_sum_.norm();
  return n > 0.0 ? Eigen::Vector3d(up_sum_ / n) : Eigen::Vector3d::Zero();
}

double horizontalAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector3d& up) {
  const Eigen::Vector3d u = up.normalized();
  const Eigen::Vector3d ha = horizontalUnit(a, u), hb = horizontalUnit(b, u);
  const double na = ha.norm(), nb = hb.norm();
  if (!(na > 0.0 && nb > 0.0) || a.normalized().cross(u).norm() < 0.1 ||
      b.normalized().cross(u).norm() < 0.1) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return std::acos(std::clamp(ha.dot(hb), -1.0, 1.0));
}

}  // namespace pdr_fusion
