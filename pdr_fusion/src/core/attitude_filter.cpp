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
  inv_accel_tolerance_ = 1.0 / config_.accel_tolerance;
  inv_turn_tolerance_ = 1.0 / config_.reference_turn_tolerance;
}

void AttitudeFilter::reset() {
  q_ = Eigen::Quaterniond::Identity();
  bias_.setZero();
  bias_confirmed_.setZero();
  batch_old_.setZero();
  batch_new_.setZero();
  batch_age_ = 0.0;
  provisional_dropped_ = false;
  initialised_ = false;
  init_while_moving_ = false;
  init_sum_.setZero();
  init_count_ = 0;
  any_sum_.setZero();
  any_count_ = 0;
  waited_ = 0.0;
  last_weight_ = 0.0;
  q_gyro_ = q_corr_ = Eigen::Quaterniond::Identity();
  window_.clear();
  window_sum_.setZero();
  clock_ = window_time_ = 0.0;
  yaw_integral_ = 0.0;
  was_still_ = true;
  start_ = -1e300;
}

void AttitudeFilter::initialiseFrom(const Eigen::Vector3d& mean_accel) {
  // The rotation taking the measured "up" (body) onto the world z axis, with no yaw about it.
  const Eigen::Vector3d up = mean_accel.normalized();
  const double roll = std::atan2(up.y(), up.z());
  const double pitch = std::atan2(-up.x(), std::hypot(up.y(), up.z()));
  q_ = quaternionFromEuler(roll, pitch, 0.0);
  q_gyro_ = q_;
  q_corr_ = Eigen::Quaterniond::Identity();
  initialised_ = true;
}

namespace {
// exp(rotation_vector / 2) as a unit quaternion. Per sample the angle is small: cos(h) and
// sin(h) / h of the half angle h by their Taylor series in h^2, as few terms as leave the first
// term left out below 3e-17 (an eighth of the rounding step of 1, 2.2e-16), else exactly. The
// tilt correction's angle is tiny (kp w |e| dt, |h| mostly below 1e-4: to h^2), the gyro's within
// a sample |h| < 0.03 up to 6 rad/s at 100 Hz (to h^6).
inline Eigen::Quaterniond expRotation(const Eigen::Vector3d& rotation_vector) {
  const double h2 = 0.25 * rotation_vector.squaredNorm();
  double c, s_over_h;
  if (h2 < 1e-8) {
    // Left out: h^4 / 24 < 4.2e-18 and h^4 / 120.
    c = 1.0 - 0.5 * h2;
    s_over_h = 1.0 - h2 * (1.0 / 6);
  } else if (h2 < 1e-3) {
    // Horner forms; coefficients 1/2!, 1/4!, 1/6! and 1/3!, 1/5!, 1/7!; left out: h^8 / 8! <
    // 2.5e-17 and h^8 / 9!.
    c = 1.0 + h2 * (-1.0 / 2 + h2 * (1.0 / 24 + h2 * (-1.0 / 720)));
    s_over_h = 1.0 + h2 * (-1.0 / 6 + h2 * (1.0 / 120 + h2 * (-1.0 / 5040)));
  } else if (h2 < 0.01) {
    // Left out: h^10 / 10! < 2.8e-17 and h^10 / 11!.
    c = 1.0 + h2 * (-1.0 / 2 + h2 * (1.0 / 24 + h2 * (-1.0 / 720 + h2 * (1.0 / 40320))));
    s_over_h = 1.0 + h2 * (-1.0 / 6 + h2 * (1.0 / 120 + h2 * (-1.0 / 5040 + h2 * (1.0 / 362880))));
  } else {
    const double h = std::sqrt(h2);
    c = std::cos(h);
    s_over_h = std::sin(h) / h;
  }
  const Eigen::Vector3d v = (0.5 * s_over_h) * rotation_vector;
  return Eigen::Quaterniond(c, v.x(), v.y(), v.z());
}

void normalise(Eigen::Quaterniond& q) { q.coeffs() *= 1.0 / std::sqrt(q.coeffs().squaredNorm()); }

// The same for a quaternion within 1e-6 of unit length (a product of unit quaternions, the
// series above): one Newton step for 1 / sqrt(n) at n = 1, (3 - n) / 2, leaves an error of the
// order of the square of the deviation (no square root, no division).
inline void renormalise(Eigen::Quaterniond& q) {
  q.coeffs() *= 0.5 * (3.0 - q.coeffs().squaredNorm());
}
}  // namespace

void AttitudeFilter::pushToWindow(const Eigen::Vector3d& f_q, double dt) {
  clock_ += dt;
  const WindowEntry e{clock_, dt, yaw_integral_, f_q * dt};
  window_.pushBack(e);
  window_sum_ += e.y;
  window_time_ += dt;
  // Samples that ended before the window leave it (the newest always stays).
  while (window_.size() > 1 && window_.front().t <= clock_ - config_.reference_window) {
    window_sum_ -= window_.front().y;
    window_time_ -= window_.front().dt;
    window_.popFront();
  }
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

  const bool windowed = config_.reference_window > 0.0 && has_gyro;
  if (!windowed) {
    const double norm_now = accel.norm();
    // Each sample on its own: q <- q * exp(...) for the gyro and the correction (no window).
    q_ = q_ * expRotation((gyro - bias_) * dt);
    last_weight_ = 0.0;
    if (norm_now > 1e-6) {
      const Eigen::Vector3d e = correction(accel / norm_now, norm_now, has_gyro);
      updateBias(e, dt, still);
      q_ = q_ * expRotation(kp_ * last_weight_ * e * dt);
    }
    normalise(q_);
    q_gyro_ = q_;
    q_corr_ = Eigen::Quaterniond::Identity();
    window_.clear();
    window_sum_.setZero();
    window_time_ = 0.0;
    return true;
  }
  // Predict with the gyro (Q, and so q = C Q), then correct with the window that ends with the
  // accelerometer sample of the same instant.
  const Eigen::Vector3d rate = gyro - bias_;
  {
    // World-z rate (for the window's turn): world z in body axes (the third row of R(q), of the
    // previous sample's q: a 0.01 s old tilt) times the body rate.
    const double qw = q_.w(), qx = q_.x(), qy = q_.y(), qz = q_.z();
    yaw_integral_ += (2.0 * (qx * qz - qw * qy) * rate.x() + 2.0 * (qy * qz + qw * qx) * rate.y() +
                      (1.0 - 2.0 * (qx * qx + qy * qy)) * rate.z()) *
                     dt;
  }
  q_gyro_ = q_gyro_ * expRotation(rate * dt);
  renormalise(q_gyro_);
  if (still != was_still_) {
    if (!still) start_ = clock_ + dt;
    was_still_ = still;
  }
  const Eigen::Vector3d f_q = q_gyro_ * accel;  // in the frame of Q
  pushToWindow(f_q, dt);
  // Still: the sample itself is the reference (gravity alone), with the innovation gate for the
  // start the motion index has not noticed yet; walking: the window's mean.
  // The window's mean has the direction of its sum: the sum's norm is taken first, and the
  // division by the window's time (for the mean's length) runs beside the square root.
  const Eigen::Vector3d& ref = still ? f_q : window_sum_;
  const double ref_norm = ref.norm();
  const double norm = still ? ref_norm : ref_norm * (1.0 / window_time_);
  last_weight_ = 0.0;
  if (norm > 1e-6) {
    // Tilt error f_hat x z, in the frame of Q: world z there is C^-1 z (the third row of R(C)),
    // and C (f x C^-1 z) = (C f) x z is the world-frame error.
    const double cw = q_corr_.w(), cx = q_corr_.x(), cy = q_corr_.y(), cz = q_corr_.z();
    const Eigen::Vector3d z_q(2.0 * (cx * cz - cw * cy), 2.0 * (cy * cz + cw * cx),
                              1.0 - 2.0 * (cx * cx + cy * cy));
    const Eigen::Vector3d e = (ref * (1.0 / ref_norm)).cross(z_q);
    last_weight_ = std::max(0.0, 1.0 - std::abs(norm - config_.gravity) * inv_accel_tolerance_);
    if (still) {
      last_weight_ *=
          std::max(config_.innovation_floor, 1.0 - e.norm() / config_.innovation_tolerance);
    } else {
      // The window's mean is gravity when the velocity at its two ends is the same: not across
      // a start (the walker began to move within the window), nor across a turn.
      const double turn = std::abs(yaw_integral_ - window_.front().yaw);
      last_weight_ *= std::max(0.0, 1.0 - turn * inv_turn_tolerance_);
      if (clock_ - start_ < config_.reference_window) last_weight_ = 0.0;
    }
    // Body-axes error for the bias integral: Q^-1 e.
    updateBias(still ? (q_gyro_.conjugate() * e).eval() : Eigen::Vector3d::Zero().eval(), dt,
               still);
    // C <- exp(C kp w e dt) C = C exp(kp w e dt).
    if (last_weight_ > 0.0) {
      q_corr_ = q_corr_ * expRotation(kp_ * last_weight_ * dt * e);
      renormalise(q_corr_);
    }
  }
  // C and Q are unit to rounding (renormalised above): so is their product, which is not carried
  // from sample to sample (no drift to remove).
  q_ = q_corr_ * q_gyro_;
  return true;
}

Eigen::Vector3d AttitudeFilter::correction(const Eigen::Vector3d& f_hat, double norm,
                                           bool has_gyro) {
  last_weight_ = std::max(0.0, 1.0 - std::abs(norm - config_.gravity) / config_.accel_tolerance);
  // World z in body axes: the third row of R(q), straight from the quaternion.
  const double qw = q_.w(), qx = q_.x(), qy = q_.y(), qz = q_.z();
  const Eigen::Vector3d v_hat(2.0 * (qx * qz - qw * qy), 2.0 * (qy * qz + qw * qx),
                              1.0 - 2.0 * (qx * qx + qy * qy));
  Eigen::Vector3d e = f_hat.cross(v_hat);
  // Innovation gate (see the header); not without a gyro (nothing carries gravity between
  // samples but the accelerometer itself).
  if (has_gyro) {
    last_weight_ *=
        std::max(config_.innovation_floor, 1.0 - e.norm() / config_.innovation_tolerance);
  }
  return e;
}

void AttitudeFilter::updateBias(const Eigen::Vector3d& e, double dt, bool still) {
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
    // Moving: the provisional increments are dropped once; after that nothing changes until the
    // walker is still again.
    if (provisional_dropped_) return;
    batch_old_.setZero();
    batch_new_.setZero();
    batch_age_ = 0.0;
  }
  provisional_dropped_ = !still;
  bias_ = bias_confirmed_ + batch_old_ + batch_new_;
}

double AttitudeFilter::roll() const { return eulerFromQuaternion(q_).x(); }
double AttitudeFilter::pitch() const { return eulerFromQuaternion(q_).y(); }

}  // namespace pdr_fusion
