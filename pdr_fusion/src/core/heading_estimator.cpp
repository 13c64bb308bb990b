#include "pdr_fusion/heading_estimator.h"

#include <cmath>

#include "pdr_fusion/attitude_filter.h"
#include "pdr_fusion/config_error.h"

namespace pdr_fusion {

MagHardIron magHardIronFromString(const std::string& s, const std::string& parameter) {
  if (s == "none") return MagHardIron::None;
  if (s == "running") return MagHardIron::Running;
  throw ConfigError(parameter + " = '" + s + "' is not one of: none, running");
}

MagHardIronBefore magHardIronBeforeFromString(const std::string& s, const std::string& parameter) {
  if (s == "uncorrected") return MagHardIronBefore::Uncorrected;
  if (s == "wait") return MagHardIronBefore::Wait;
  throw ConfigError(parameter + " = '" + s + "' is not one of: uncorrected, wait");
}

const char* toString(MagHardIron m) { return m == MagHardIron::None ? "none" : "running"; }
const char* toString(MagHardIronBefore m) {
  return m == MagHardIronBefore::Uncorrected ? "uncorrected" : "wait";
}

double wrapAngleSlow(double a) {
  // [-pi, pi): subtract whole turns (floor instead of fmod: the unwrapped yaw of a long walk
  // with many turns is wrapped at every sample).
  a -= 2.0 * M_PI * std::floor((a + M_PI) * (0.5 / M_PI));
  return a >= M_PI ? a - 2.0 * M_PI : a;
}

HeadingEstimator::HeadingEstimator(const HeadingConfig& config)
    : config_(config), yaw_(config.initial_yaw) {
  validate(config_);
  p_bb_ = config_.initial_bias_sigma * config_.initial_bias_sigma;
  noise_density2_ = config_.gyro_noise_density * config_.gyro_noise_density;
  bias_random_walk2_ = config_.bias_random_walk * config_.bias_random_walk;
}

void HeadingEstimator::reset() {
  yaw_ = config_.initial_yaw;
  p_yy_ = 0.0;
  p_yb_ = 0.0;
  learning_ = false;
  mag_aligned_ = false;
  provisional_.clear();
}

double HeadingEstimator::yaw() const { return wrapAngle(yaw_); }

double HeadingEstimator::update(double dt, const Eigen::Vector3d& gyro, double roll, double pitch,
                                bool stationary) {
  return update(dt, gyro, std::sin(roll), std::cos(roll), std::cos(pitch), stationary);
}

void HeadingEstimator::propagate(double dt, double gain) {
  // Covariance of [yaw, b] with yaw_dot = rate - b_err: F = [[1, -dt], [0, 1]].
  const double arw = noise_density2_ * gain * gain;
  p_yy_ += dt * (-2.0 * gain * p_yb_) + dt * dt * gain * gain * p_bb_ + arw * dt;
  p_yb_ -= dt * gain * p_bb_;
}

void HeadingEstimator::learnFrom(const Eigen::Vector3d& gyro) {
  // Scalar Kalman update of each bias axis with the raw rate as measurement.
  const double r = config_.bias_measurement_sigma * config_.bias_measurement_sigma;
  const double k = p_bb_ / (p_bb_ + r);
  bias_ += k * (gyro - bias_);
  // The yaw error correlated with the old bias error is not observable here; drop the
  // correlation in proportion (the bias error it came from shrinks).
  p_yb_ *= (1.0 - k);
  p_bb_ *= (1.0 - k);
}

void HeadingEstimator::dropProvisional(double gain) {
  // Not stationary after all: the held yaw increments and the variance growth are restored.
  for (std::size_t i = 0; i < provisional_.size(); ++i) {
    yaw_ += provisional_[i].held_yaw;
    propagate(provisional_[i].dt, gain);
  }
  provisional_.clear();
}

double HeadingEstimator::update(double dt, const Eigen::Vector3d& gyro, double sin_roll,
                                double cos_roll, double cos_pitch, bool stationary) {
  return update(dt, gyro, sin_roll, cos_roll, cos_pitch,
                std::abs(cos_pitch) > 1e-3 ? 1.0 / cos_pitch : 0.0, stationary);
}

double HeadingEstimator::update(double dt, const Eigen::Vector3d& gyro, double sin_roll,
                                double cos_roll, double cos_pitch, double inv_cos_pitch,
                                bool stationary) {
  return advance(dt, gyro, sin_roll, cos_roll, inv_cos_pitch, cos_pitch, inv_cos_pitch, stationary);
}

double HeadingEstimator::updateFromLevelRow(double dt, const Eigen::Vector3d& gyro, double r21,
                                            double r22, double cos_pitch, double inv_cos_pitch,
                                            bool stationary) {
  // (sin(roll) wy + cos(roll) wz) / cos(pitch) = (R21 wy + R22 wz) / cos^2(pitch): the
  // reciprocal does not wait for the square root of cos(pitch) (unused at gimbal lock).
  return advance(dt, gyro, r21, r22, 1.0 / (r21 * r21 + r22 * r22), cos_pitch, inv_cos_pitch,
                 stationary);
}

double HeadingEstimator::advance(double dt, const Eigen::Vector3d& gyro, double a, double b,
                                 double scale, double cos_pitch, double inv_cos_pitch,
                                 bool stationary) {
  if (!(dt > 0.0)) return yaw();
  clock_ += dt;
  const Eigen::Vector3d wc = gyro - bias_;
  learning_ =
      stationary && wc.squaredNorm() < config_.bias_rate_threshold * config_.bias_rate_threshold;
  double rate = 0.0, gain = 1.0;
  if (std::abs(cos_pitch) > 1e-3) {
    rate = (a * wc.y() + b * wc.z()) * scale;
    gain = std::abs(inv_cos_pitch);
  } else {
    ++gimbal_lock_;  // heading undefined at pitch +-90 degrees: hold it
  }
  if (learning_) {
    // Provisional: the yaw is held and the sample waits until it is bias_confirm_time old.
    provisional_.pushBack({gyro, clock_, dt, rate * dt});
    while (!provisional_.empty() && clock_ - provisional_.front().t >= config_.bias_confirm_time) {
      learnFrom(provisional_.front().gyro);
      provisional_.popFront();
    }
  } else {
    if (!provisional_.empty()) dropProvisional(gain);
    yaw_ += rate * dt;
    propagate(dt, gain);
  }
  p_bb_ += bias_random_walk2_ * dt;
  return yaw();
}

void HeadingEstimator::setMagReference(double norm, double dip) {
  mag_ref_norm_ = norm;
  mag_ref_dip_ = dip;
  have_mag_ref_ = true;
}

bool HeadingEstimator::updateMagnetometer(double dt, const Eigen::Vector3d& mag, double roll,
                                          double pitch) {
  if (!config_.use_magnetometer || !(dt > 0.0) || !mag.allFinite() || mag.norm() <= 0.0) {
    return false;
  }
  // Field in the yaw-free tilted frame.
  const Eigen::Vector3d m = quaternionFromEuler(roll, pitch, 0.0) * mag;
  const double norm = m.norm();
  const double dip = std::atan2(-m.z(), std::hypot(m.x(), m.y()));
  if (!have_mag_ref_) {
    mag_ref_norm_ = norm;
    mag_ref_dip_ = dip;
    have_mag_ref_ = true;
  }
  if (std::abs(norm - mag_ref_norm_) > config_.mag_norm_tolerance * mag_ref_norm_ ||
      std::abs(dip - mag_ref_dip_) > config_.mag_dip_tolerance) {
    ++mag_rejected_;
    return false;
  }
  // Rz(yaw) * m_horizontal points north (+y): yaw = pi/2 - atan2(my, mx).
  const double mag_yaw = M_PI / 2.0 - std::atan2(m.y(), m.x()) + config_.mag_declination;
  if (config_.mag_initial_yaw && !mag_aligned_) {
    // The start heading from the field (the yaw integral restarts there; the gyro carries it on).
    yaw_ = wrapAngle(mag_yaw);
    mag_aligned_ = true;
    ++mag_accepted_;
    return true;
  }
  if (!(config_.mag_gain > 0.0)) {
    ++mag_accepted_;
    return true;
  }
  const double innovation = wrapAngle(mag_yaw - yaw_);
  const double k = std::min(1.0, config_.mag_gain * dt);
  yaw_ += k * innovation;
  p_yy_ *= (1.0 - k) * (1.0 - k);
  ++mag_accepted_;
  return true;
}

}  // namespace pdr_fusion
