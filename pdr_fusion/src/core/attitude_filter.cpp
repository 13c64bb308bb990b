#include "pdr_fusion/attitude_filter.h"

#include <algorithm>
#include <cmath>

#include "pdr_fusion/config_error.h"

namespace pdr_fusion {

Eigen::Quaterniond quaternionFromEuler(double roll, double pitch, double yaw) {
  // Rz(yaw) Ry(pitch) Rx(roll) from the half angles (the product of the three axis rotations).
  const double cr = std::cos(0.5 * roll), sr = std::sin(0.5 * roll);
  const double cp = std::cos(0.5 * pitch), sp = std::sin(0.5 * pitch);
  const double cy = std::cos(0.5 * yaw), sy = std::sin(0.5 * yaw);
  return Eigen::Quaterniond(cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr,
                            cy * sp * cr + sy * cp * sr, sy * cp * cr - cy * sp * sr);
}

Eigen::Vector3d eulerFromQuaternion(const Eigen::Quaterniond& q_in) {
  // The rotation matrix entries that the ZYX angles need, straight from the unit quaternion.
  const Eigen::Quaterniond q = q_in.normalized();
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double r20 = 2.0 * (x * z - w * y);
  const double r21 = 2.0 * (y * z + w * x);
  const double r22 = 1.0 - 2.0 * (x * x + y * y);
  const double r10 = 2.0 * (x * y + w * z);
  const double r00 = 1.0 - 2.0 * (y * y + z * z);
  const double pitch = std::asin(std::clamp(-r20, -1.0, 1.0));
  const double roll = std::atan2(r21, r22);
  const double yaw = std::atan2(r10, r00);
  return {roll, pitch, yaw};
}

Eigen::Vector2d tiltFromQuaternion(const Eigen::Quaterniond& q_in) {
  const Eigen::Quaterniond q = q_in.normalized();
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double r20 = 2.0 * (x * z - w * y);
  const double r21 = 2.0 * (y * z + w * x);
  const double r22 = 1.0 - 2.0 * (x * x + y * y);
  return {std::atan2(r21, r22), std::asin(std::clamp(-r20, -1.0, 1.0))};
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
                            bool still, bool has_gyro) {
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

  // Rotations by (nearly) unit quaternions; q is renormalised once per sample, at the end.
  auto rotate = [this](const Eigen::Vector3d& rotation_vector) {
    // q <- q * exp(rotation_vector / 2). Per sample the angle is small: cos(h) and sin(h) / h of
    // the half angle h by their series (truncation below 1e-13 for h < 0.1), else exactly.
    const double h2 = 0.25 * rotation_vector.squaredNorm();
    if (!(h2 > 0.0)) return;
    double c, s_over_h;
    if (h2 < 0.01) {
      // Horner forms of the Taylor series; coefficients 1/2!, 1/4!, ... and 1/3!, 1/5!, ...
      c = 1.0 + h2 * (-1.0 / 2 + h2 * (1.0 / 24 + h2 * (-1.0 / 720 + h2 * (1.0 / 40320))));
      s_over_h =
          1.0 + h2 * (-1.0 / 6 + h2 * (1.0 / 120 + h2 * (-1.0 / 5040 + h2 * (1.0 / 362880))));
    } else {
      const double h = std::sqrt(h2);
      c = std::cos(h);
      s_over_h = std::sin(h) / h;
    }
    const Eigen::Vector3d v = (0.5 * s_over_h) * rotation_vector;
    q_ = q_ * Eigen::Quaterniond(c, v.x(), v.y(), v.z());
  };
  // Predict with the gyro, then correct with the accelerometer sample of the same instant (no
  // one-sample lag between the two).
  rotate((gyro - bias_) * dt);
  const double norm = accel.norm();
  last_weight_ = 0.0;
  if (norm > 1e-6) {
    last_weight_ = std::max(0.0, 1.0 - std::abs(norm - g) / config_.accel_tolerance);
    const Eigen::Vector3d f_hat = accel / norm;
    // World z in body axes: the third row of R(q), straight from the quaternion.
    const double qw = q_.w(), qx = q_.x(), qy = q_.y(), qz = q_.z();
    const Eigen::Vector3d v_hat(2.0 * (qx * qz - qw * qy), 2.0 * (qy * qz + qw * qx),
                                1.0 - 2.0 * (qx * qx + qy * qy));
    const Eigen::Vector3d e = f_hat.cross(v_hat);
    // Innovation gate: a tilt error only builds up slowly (gyro bias, the filter's own
    // dynamics), while the walker's own horizontal acceleration turns the measured specific
    // force away from the gravity the gyro carried at once (0.1 rad per 1 m/s^2), before |f|
    // or a variance-based motion index notice (a gait initiation changes |f| by a^2 / 2g only).
    if (has_gyro) {
      last_weight_ *=
          std::max(config_.innovation_floor, 1.0 - e.norm() / config_.innovation_tolerance);
    }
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
  q_.coeffs() *= 1.0 / std::sqrt(q_.coeffs().squaredNorm());
  return true;
}

double AttitudeFilter::roll() const { return eulerFromQuaternion(q_).x(); }
double AttitudeFilter::pitch() const { return eulerFromQuaternion(q_).y(); }

}  // namespace pdr_fusion
