#include "pdr_fusion/moving_detector.h"

#include <algorithm>
#include <cmath>

#include "pdr_fusion/config_error.h"

namespace pdr_fusion {

MovingDetector::MovingDetector(const MovingDetectorConfig& config) : config_(config) {
  validate(config_);
  inv_accel_threshold2_ = 1.0 / (config_.accel_std_threshold * config_.accel_std_threshold);
  inv_gyro_threshold2_ = 1.0 / (config_.gyro_std_threshold * config_.gyro_std_threshold);
}

void MovingDetector::reset() {
  window_.clear();
  sa_ = saa_ = sw_ = sww_ = 0.0;
  have_offset_ = false;
  index_ = -1.0;
}

double MovingDetector::update(double t, const Eigen::Vector3d& accel, const Eigen::Vector3d& gyro,
                              bool has_gyro) {
  const double a = accel.norm();
  last_a_ = a;
  const double w = has_gyro ? gyro.norm() : 0.0;
  if (!have_offset_) {
    a0_ = a;
    w0_ = w;
    have_offset_ = true;
  }
  const Entry e{t, a - a0_, w - w0_};
  window_.pushBack(e);
  sa_ += e.a;
  saa_ += e.a * e.a;
  sw_ += e.w;
  sww_ += e.w * e.w;
  while (!window_.empty() && window_.front().t <= t - config_.window) {
    const Entry& o = window_.front();
    sa_ -= o.a;
    saa_ -= o.a * o.a;
    sw_ -= o.w;
    sww_ -= o.w * o.w;
    window_.popFront();
  }
  // Means by one reciprocal of the count (multiplications instead of four divisions), divided
  // again only when the count changed (a steady rate: one sample in, one out).
  if (window_.size() != inv_n_count_) {
    inv_n_count_ = window_.size();
    inv_n_ = 1.0 / static_cast<double>(inv_n_count_);
  }
  const double inv_n = inv_n_;
  const double mean_a = sa_ * inv_n, mean_w = sw_ * inv_n;
  const double var_a = std::max(0.0, saa_ * inv_n - mean_a * mean_a);
  const double var_w = std::max(0.0, sww_ * inv_n - mean_w * mean_w);
  // max(std_a / ta, std_w / tw) with one square root.
  double ratio2 = var_a * inv_accel_threshold2_;
  if (has_gyro) ratio2 = std::max(ratio2, var_w * inv_gyro_threshold2_);
  index_ = std::sqrt(ratio2) - 1.0;
  return index_;
}

}  // namespace pdr_fusion
