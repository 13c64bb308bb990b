#include "pdr_fusion/step_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pdr_fusion/config_error.h"

namespace pdr_fusion {

namespace {
constexpr std::size_t kHistory = 7;
}

StepDetector::StepDetector(const StepDetectorConfig& config)
    : config_(config), last_step_t_(-std::numeric_limits<double>::infinity()) {
  validate(config_);
}

void StepDetector::resetIntegrators() {
  hp_prev_in_ = hp_out_ = vel_ = lp_ = 0.0;
  filt_init_ = false;
  signal_ = 0.0;
  seeking_peak_ = true;
  have_trough_ = false;
  tracker_init_ = false;
  feat_started_ = false;
  was_moving_ = false;
}

std::vector<StepEvent> StepDetector::bridgeGap(double t_last_sample, double t_resume) {
  std::vector<StepEvent> out;
  const double gap = t_resume - t_last_sample;
  const bool walking = was_moving_ && last_event_ && periods_.size() >= 3 &&
                       t_last_sample - last_step_t_ <= config_.max_step_interval;
  if (walking && gap <= config_.bridge_max_gap) {
    const double period = medianOf(periods_);
    // Heel strikes expected at last + k * period that fell before the data resumed.
    // Heel strikes expected at last + k * period before the data resumed; one due within half a
    // period after resuming is counted too (the tracker needs a trough first to see it).
    const long n = std::lround((t_resume - last_step_t_) / period);
    for (long k = 1; k <= n; ++k) {
      StepEvent e = *last_event_;
      e.t = last_step_t_ + period;
      e.index = count_++;
      e.period = period;
      e.frequency = 1.0 / period;
      last_step_t_ = e.t;
      last_event_ = e;
      ++bridged_;
      out.push_back(e);
    }
  }
  resetIntegrators();
  return out;
}

void StepDetector::reset() {
  resetIntegrators();
  amplitudes_.clear();
  periods_.clear();
  last_step_t_ = -std::numeric_limits<double>::infinity();
  count_ = 0;
  last_event_.reset();
}

double StepDetector::medianOf(const std::deque<double>& d) const {
  std::vector<double> v(d.begin(), d.end());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

void StepDetector::resetFeatures(double t) {
  feat_start_t_ = t;
  feat_started_ = true;
  strength_ = 0.0;
  vmin_ = std::numeric_limits<double>::infinity();
  vmax_ = -std::numeric_limits<double>::infinity();
  hsin_ = hcos_ = hvar_ = 0.0;
  hvalid_ = true;
}

bool StepDetector::accept(double t_peak, double amplitude, double index_at_peak, double index_now) {
  const bool vel = config_.method == StepMethod::ForwardVelocity;
  double floor = vel ? config_.min_amplitude_velocity : config_.min_amplitude_vertical;
  if (!amplitudes_.empty()) {
    floor = std::max(floor, config_.relative_amplitude * medianOf(amplitudes_));
  }
  if (amplitude < floor) return false;
  if (!(index_at_peak > 0.0 || index_now > 0.0)) return false;
  double min_interval = config_.min_step_interval;
  if (periods_.size() >= 3) {
    min_interval = std::max(min_interval, config_.cadence_fraction * medianOf(periods_));
  }
  if (t_peak - last_step_t_ < min_interval) return false;
  return true;
}

std::optional<StepEvent> StepDetector::update(const StepInput& in) {
  const double g = config_.gravity;
  const double dt = in.dt;
  // Signal.
  if (!filt_init_ || !(dt > 0.0)) {
    hp_prev_in_ = in.forward_accel;
    hp_out_ = 0.0;
    vel_ = 0.0;
    lp_ = in.vertical_accel;
    filt_init_ = true;
  } else if (config_.method == StepMethod::ForwardVelocity) {
    const double wc = 2.0 * M_PI * config_.velocity_highpass_hz;
    const double alpha = 1.0 / (1.0 + wc * dt);  // first-order high-pass, backward Euler
    hp_out_ = alpha * (hp_out_ + in.forward_accel - hp_prev_in_);
    hp_prev_in_ = in.forward_accel;
    vel_ = alpha * (vel_ + hp_out_ * dt);  // leaky integral, same corner
  } else {
    const double wc = 2.0 * M_PI * config_.vertical_lowpass_hz;
    const double beta = wc * dt / (1.0 + wc * dt);
    lp_ += beta * (in.vertical_accel - lp_);
  }
  signal_ = config_.method == StepMethod::ForwardVelocity ? vel_ : lp_;

  // Motion onset and features.
  const bool moving = in.moving_index > 0.0;
  if (moving && !was_moving_ && in.t - last_step_t_ > config_.max_step_interval) {
    motion_onset_t_ = in.t;
    resetFeatures(in.t);
  }
  was_moving_ = moving;
  if (!feat_started_) resetFeatures(in.t);
  if (dt > 0.0) strength_ += std::abs(in.specific_force_norm - g) * dt;
  vmin_ = std::min(vmin_, in.vertical_accel);
  vmax_ = std::max(vmax_, in.vertical_accel);
  hsin_ += std::sin(in.heading);
  hcos_ += std::cos(in.heading);
  hvar_ = in.heading_variance;
  hvalid_ = hvalid_ && in.heading_valid;

  // Peak tracker with hysteresis.
  const bool vel = config_.method == StepMethod::ForwardVelocity;
  double hyst = config_.hysteresis_fraction *
                (vel ? config_.min_amplitude_velocity : config_.min_amplitude_vertical);
  if (!amplitudes_.empty()) {
    hyst = std::max(
        hyst, config_.hysteresis_fraction * config_.relative_amplitude * medianOf(amplitudes_));
  }
  const double s = signal_;
  if (!tracker_init_) {
    ext_val_ = s;
    ext_t_ = in.t;
    ext_index_ = in.moving_index;
    seeking_peak_ = true;
    tracker_init_ = true;
    return std::nullopt;
  }
  std::optional<StepEvent> out;
  if (seeking_peak_) {
    if (s > ext_val_) {
      ext_val_ = s;
      ext_t_ = in.t;
      ext_index_ = in.moving_index;
    } else if (s < ext_val_ - hyst) {
      // Peak confirmed.
      if (have_trough_) {
        const double amplitude = ext_val_ - last_trough_;
        if (accept(ext_t_, amplitude, ext_index_, in.moving_index)) {
          StepEvent e;
          e.t = ext_t_;
          e.index = count_++;
          double period = ext_t_ - last_step_t_;
          if (!(period <= config_.max_step_interval)) {
            period = std::clamp(ext_t_ - motion_onset_t_, config_.min_step_interval,
                                config_.max_step_interval);
          } else {
            periods_.push_back(period);
            if (periods_.size() > kHistory) periods_.pop_front();
          }
          e.period = period;
          e.frequency = 1.0 / period;
          e.strength = strength_;
          e.vertical_p2p = std::isfinite(vmax_ - vmin_) ? vmax_ - vmin_ : 0.0;
          e.heading = std::atan2(hsin_, hcos_);
          e.heading_variance = hvar_;
          e.heading_valid = hvalid_;
          amplitudes_.push_back(amplitude);
          if (amplitudes_.size() > kHistory) amplitudes_.pop_front();
          last_step_t_ = ext_t_;
          resetFeatures(in.t);
          last_event_ = e;
          out = e;
        }
      }
      seeking_peak_ = false;
      ext_val_ = s;
      ext_t_ = in.t;
    }
  } else {
    if (s < ext_val_) {
      ext_val_ = s;
      ext_t_ = in.t;
    } else if (s > ext_val_ + hyst) {
      last_trough_ = ext_val_;
      have_trough_ = true;
      seeking_peak_ = true;
      ext_val_ = s;
      ext_t_ = in.t;
      ext_index_ = in.moving_index;
    }
  }
  return out;
}

}  // namespace pdr_fusion
