#include "pdr_fusion/attitude_filter.h"

#include <algorithm>
#include <cmath>

#include "pdr_fusion/config_error.h"

namespace pdr_fusion {

Eigen::Quaterniond quaternionFromEuler(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

Eigen::Vector3d eulerFromQuaternion(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return {roll, pitch, yaw};
}

AttitudeFilter::AttitudeFilter(const AttitudeConfig& config) : config_(config) {
  validate(config_);
  const double wn = 2.0 * M_PI * config_.crossover_hz;
  kp_ = 2.0 * config_.damping * wn;
  ki_ = wn * wn;
}

void AttitudeFilter::reset() {
  q_ = Eigen::Quaterniond::Identity();
  bias_.setZero();
  bias_confirmed_.setZero();
  batch_old_.setZero();
  batch_new_.setZero();
  batch_age_ = 0.0;
  initialised_ = false;
  init_while_moving_ = false;
  init_sum_.setZero();
  init_count_ = 0;
  any_sum_.setZero();
  any_count_ = 0;
  waited_ = 0.0;
  last_weight_ = 0.0;
}

void AttitudeFilter::initialiseFrom(const Eigen::Vector3d& mean_accel) {
  // The rotation taking the measured "up" (body) onto the world z axis, with no yaw about it.
  const Eigen::Vector3d up = mean_accel.normalized();
  const double roll = std::atan2(up.y(), up.z());
  const double pitch = std::atan2(-up.x(), std::hypot(up.y(), up.z()));
  q_ = quaternionFromEuler(roll, pitch, 0.0);
  initialised_ = true;
}

bool AttitudeFilter::update(double dt, const Eigen::Vector3d& accel, const Eigen::Vector3d& gyro,
                            bool still) {
  const double g = config_.gravity;
  if (!initialised_) {
    const bool still = std::abs(accel.norm() - g) < config_.init_accel_tolerance &&
                       gyro.norm() < config_.init_gyro_tolerance;
    if (dt > 0.0) waited_ += dt;
    any_sum_ += accel;
    ++any_count_;
    if (still) {
      init_sum_ += accel;
      ++init_count_;
    } else {
      init_sum_.setZero();
      init_count_ = 0;
    }
    if (init_count_ >= config_.init_samples) {
      initialiseFrom(init_sum_ / init_count_);
    } else if (waited_ >= config_.init_timeout && any_sum_.norm() > 0.0) {
      initialiseFrom(any_sum_ / any_count_);
      init_while_moving_ = true;
    }
    return initialised_;
  }
  if (!(dt > 0.0)) return true;

  auto rotate = [this](const Eigen::Vector3d& rotation_vector) {
    const double angle = rotation_vector.norm();
    if (angle > 0.0) {
      q_ = q_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle));
      q_.normalize();
    }
  };
  // Predict with the gyro, then correct with the accelerometer sample of the same instant (no
  // one-sample lag between the two).
  rotate((gyro - bias_) * dt);
  const double norm = accel.norm();
  last_weight_ = 0.0;
  if (norm > 1e-6) {
    last_weight_ = std::max(0.0, 1.0 - std::abs(norm - g) / config_.accel_tolerance);
    if (!still) last_weight_ *= config_.moving_accel_weight;
    const Eigen::Vector3d f_hat = accel / norm;
    const Eigen::Vector3d v_hat = q_.conjugate() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d e = f_hat.cross(v_hat);
    if (still) {
      batch_new_ -= ki_ * last_weight_ * e * dt;
      batch_age_ += dt;
      if (batch_age_ >= config_.bias_confirm_time) {
        bias_confirmed_ += batch_old_;
        batch_old_ = batch_new_;
        batch_new_.setZero();
        batch_age_ = 0.0;
      }
    } else {
      batch_old_.setZero();
      batch_new_.setZero();
      batch_age_ = 0.0;
    }
    bias_ = bias_confirmed_ + batch_old_ + batch_new_;
    rotate(kp_ * last_weight_ * e * dt);
  }
  return true;
}

double AttitudeFilter::roll() const { return eulerFromQuaternion(q_).x(); }
double AttitudeFilter::pitch() const { return eulerFromQuaternion(q_).y(); }

}  // namespace pdr_fusion
