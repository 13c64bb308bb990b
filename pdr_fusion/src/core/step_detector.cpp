#include "pdr_fusion/step_detector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "pdr_fusion/config_error.h"

namespace pdr_fusion {

namespace {
constexpr std::size_t kHistory = 7;
constexpr double kQuietTime = 1.0;    // [s] of velocity below the floor that make a motion onset
constexpr double kForceWindow = 2.0;  // [s] of |f| kept for the standing check

// The median (upper median for an even count) of a short history. The histories hold at most
// kHistory values: they are sorted partially in a buffer on the stack, not in a new std::vector
// (a malloc and a free per peak candidate). The same element as nth_element over a vector.
double medianOfValues(const std::deque<double>& d) {
  constexpr std::size_t kBuffer = 16;
  if (d.size() > kBuffer) {
    std::vector<double> v(d.begin(), d.end());
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  }
  std::array<double, kBuffer> buffer;
  double* const begin = buffer.data();
  double* const end = std::copy(d.begin(), d.end(), begin);
  double* const middle = begin + d.size() / 2;
  std::nth_element(begin, middle, end);
  return *middle;
}
}  // namespace

StepDetector::StepDetector(const StepDetectorConfig& config)
    : config_(config), last_step_t_(-std::numeric_limits<double>::infinity()) {
  validate(config_);
  vel_tracker_.min_amplitude = config_.min_amplitude_velocity;
  vert_tracker_.min_amplitude = config_.min_amplitude_vertical;
  for (PeakTracker* t : {&vel_tracker_, &vert_tracker_}) {
    t->relative_amplitude = config_.relative_amplitude;
    t->hysteresis_fraction = config_.hysteresis_fraction;
  }
}

void StepDetector::resetIntegrators() {
  hp_prev_in_ = hp_out_ = vel_ = lp_ = 0.0;
  filt_init_ = false;
  signal_ = 0.0;
  vel_tracker_.resetOscillation();
  vert_tracker_.resetOscillation();
  feat_started_ = false;
  was_moving_ = false;
  closing_check_ = false;
  force_window_.clear();
  lateral_changes_.clear();
}

void StepDetector::emit(StepEvent e, std::vector<StepEvent>& out) {
  e.index = count_++;
  last_event_ = e;
  out.push_back(e);
}

void StepDetector::flushStart(std::vector<StepEvent>& out) {
  for (const StepEvent& e : held_) emit(e, out);
  held_.clear();
  in_start_ = false;
}

void StepDetector::confirmStart(std::vector<StepEvent>& out) {
  // The bout's cadence from its later steps (the first two periods may hold postural
  // adjustments themselves).
  std::deque<double> bout_periods;
  for (std::size_t i = 2; i < held_.size(); ++i) bout_periods.push_back(held_[i].period);
  const double cadence_period = medianOf(bout_periods);
  const double min_start_interval = config_.start_cadence_fraction * cadence_period;
  const double min_onset_lead = config_.start_onset_fraction * cadence_period;
  // The held steps' periods are the newest entries of periods_ (the first step of a bout has
  // none); they are rebuilt from the steps kept.
  for (std::size_t i = 1; i < held_.size() && !periods_.empty(); ++i) periods_.pop_back();
  while (held_.size() > 2 && (held_[1].t - held_[0].t < min_start_interval ||
                              held_[0].t - bout_onset_t_ < min_onset_lead)) {
    // held_[0] was no heel strike: its interval belongs to the next step, which now opens the
    // bout (period since the motion began, as a first step's).
    StepEvent& next = held_[1];
    next.period = std::clamp(held_[0].period + next.period, config_.min_step_interval,
                             config_.max_step_interval);
    next.frequency = 1.0 / next.period;
    next.strength += held_[0].strength;
    next.vertical_p2p = std::max(next.vertical_p2p, held_[0].vertical_p2p);
    held_.erase(held_.begin());
    ++rejected_start_;
  }
  // The first step from standing can be too smooth for the velocity peak (a slow start whose
  // moving index rises only at the first heel strike): forward motion that began more than two
  // cadence periods before the first heel strike found (APA and swing of a first step take
  // 1.3-1.8 periods), but not more than three, means one first step went unseen: inferred one
  // period before it, with its features.
  const double lead = held_.front().t - vel_onset_t_;
  if (config_.method != StepMethod::VerticalAcceleration && lead > 2.0 * cadence_period &&
      lead <= 3.0 * cadence_period) {
    StepEvent first = held_.front();
    first.t -= cadence_period;
    first.period =
        std::clamp(lead - cadence_period, config_.min_step_interval, config_.max_step_interval);
    first.frequency = 1.0 / first.period;
    held_.front().period = cadence_period;
    held_.front().frequency = 1.0 / cadence_period;
    held_.insert(held_.begin(), first);
    ++inferred_first_;
  }
  for (std::size_t i = 1; i < held_.size(); ++i) {
    periods_.push_back(held_[i].period);
    if (periods_.size() > kHistory) periods_.pop_front();
  }
  flushStart(out);
}

std::vector<StepEvent> StepDetector::bridgeGap(double t_last_sample, double t_resume) {
  std::vector<StepEvent> out;
  flushStart(out);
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
      e.period = period;
      e.frequency = 1.0 / period;
      last_step_t_ = e.t;
      ++bridged_;
      emit(e, out);
    }
  }
  resetIntegrators();
  return out;
}

void StepDetector::reset() {
  resetIntegrators();
  vel_tracker_.amplitudes.clear();
  vert_tracker_.amplitudes.clear();
  periods_.clear();
  last_step_t_ = -std::numeric_limits<double>::infinity();
  count_ = 0;
  last_event_.reset();
  held_.clear();
  in_start_ = false;
  vel_onset_t_ = std::numeric_limits<double>::infinity();
  last_loud_t_ = -std::numeric_limits<double>::infinity();
  troughs_.clear();
  sways_.clear();
  sway_median_ = 0.0;
  step_side_ = 0.0;
  after_until_ = 0.0;
  after_turn_ = after_span_ = 0.0;
  closing_check_ = closing_done_ = false;
  closing_inferred_t_ = 0.0;
  last_taken_.reset();
  activities_.clear();
  activity_median_ = 0.0;
}

double StepDetector::activityOver(double t_from) const {
  double n = 0.0, sum = 0.0, sum2 = 0.0;
  for (std::size_t i = force_window_.size(); i-- > 0;) {
    const auto& [t, f] = force_window_[i];
    if (t < t_from) break;
    n += 1.0;
    sum += f;
    sum2 += f * f;
  }
  if (n < 2.0) return 0.0;
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

int StepDetector::lateralSwingsUntil(double t_peak) const {
  int n = 0;
  for (double t : lateral_changes_) n += t > last_step_t_ && t <= t_peak;
  return n;
}

double StepDetector::medianOf(const std::deque<double>& d) const { return medianOfValues(d); }

void StepDetector::resetFeatures(double t) {
  feat_start_t_ = t;
  feat_started_ = true;
  strength_ = 0.0;
  vmin_ = std::numeric_limits<double>::infinity();
  vmax_ = -std::numeric_limits<double>::infinity();
  hsin_ = hcos_ = hvar_ = 0.0;
  turn_angle_ = 0.0;
  sway_abs_ = 0.0;
  sway_sign_ = 0.0;
  hvalid_ = true;
}

bool StepDetector::intervalAllows(double t_peak) const {
  double min_interval = config_.min_step_interval;
  if (periods_.size() >= 3) {
    min_interval = std::max(min_interval, config_.cadence_fraction * medianOf(periods_));
  }
  return t_peak - last_step_t_ >= min_interval;
}

bool StepDetector::stopDeceleration() const {
  if (config_.stop_trough_fraction <= 0.0 || config_.method == StepMethod::VerticalAcceleration ||
      troughs_.size() < 3) {
    return false;
  }
  const double walking = medianOf(troughs_);
  return walking < 0.0 && vel_min_since_step_ <= config_.stop_trough_fraction * walking;
}

void StepDetector::update(const StepInput& in, std::vector<StepEvent>& emitted) {
  const double g = config_.gravity;
  const double dt = in.dt;
  // Signal.
  if (!filt_init_ || !(dt > 0.0)) {
    hp_prev_in_ = in.forward_accel;
    hp_out_ = 0.0;
    vel_ = 0.0;
    lat_prev_in_ = in.lateral_accel;
    lat_hp_ = lat_vel_ = 0.0;
    lp_ = in.vertical_accel;
    filt_init_ = true;
  } else {
    if (dt != filter_dt_) {
      // The filter constants for this dt (the same dt sample after sample: two divisions saved).
      filter_dt_ = dt;
      const double wc = 2.0 * M_PI * config_.velocity_highpass_hz;
      alpha_ = 1.0 / (1.0 + wc * dt);  // first-order high-pass, backward Euler
      const double wl = 2.0 * M_PI * config_.vertical_lowpass_hz;
      beta_ = wl * dt / (1.0 + wl * dt);
    }
    const double alpha = alpha_;
    hp_out_ = alpha * (hp_out_ + in.forward_accel - hp_prev_in_);
    hp_prev_in_ = in.forward_accel;
    vel_ = alpha * (vel_ + hp_out_ * dt);  // leaky integral, same corner
    lat_hp_ = alpha * (lat_hp_ + in.lateral_accel - lat_prev_in_);
    lat_prev_in_ = in.lateral_accel;
    lat_vel_ = alpha * (lat_vel_ + lat_hp_ * dt);
    lp_ += beta_ * (in.vertical_accel - lp_);
  }
  signal_ = config_.method == StepMethod::VerticalAcceleration ? lp_ : vel_;
  vel_min_since_step_ = std::min(vel_min_since_step_, vel_);
  // Onset of forward motion: the velocity leaves the amplitude floor after a quiet second.
  if (std::abs(vel_) >= config_.min_amplitude_velocity) {
    if (in.t - last_loud_t_ > kQuietTime) vel_onset_t_ = in.t;
    last_loud_t_ = in.t;
  }

  // Motion onset and features.
  const bool moving = in.moving_index > 0.0;
  if (moving && !was_moving_ && in.t - last_step_t_ > config_.max_step_interval) {
    motion_onset_t_ = in.t;
    resetFeatures(in.t);
  }
  was_moving_ = moving;
  if (!feat_started_) resetFeatures(in.t);
  if (dt > 0.0) strength_ += std::abs(in.specific_force_norm - g) * dt;
  force_window_.pushBack({in.t, in.specific_force_norm - g});
  while (force_window_.front().first < in.t - kForceWindow) force_window_.popFront();
  vmin_ = std::min(vmin_, in.vertical_accel);
  vmax_ = std::max(vmax_, in.vertical_accel);
  if (in.heading_cos != 0.0 || in.heading_sin != 0.0) {
    hsin_ += in.heading_sin;
    hcos_ += in.heading_cos;
  } else {
    hsin_ += std::sin(in.heading);
    hcos_ += std::cos(in.heading);
  }
  if (dt > 0.0) turn_angle_ += std::abs(in.yaw_rate) * dt;
  // Lateral sway: one swing (a sign change of the lateral velocity beyond the hysteresis) per step.
  {
    const double h = 0.5 * config_.min_amplitude_velocity;
    const int side = lat_vel_ > h ? 1 : (lat_vel_ < -h ? -1 : 0);
    if (side != 0 && side != lateral_side_) {
      if (lateral_side_ != 0) lateral_changes_.push_back(in.t);
      lateral_side_ = side;
    }
    // Only the changes after the last step's peak are counted; the rest bounded while standing.
    while (!lateral_changes_.empty() &&
           (lateral_changes_.front() <= last_step_t_ ||
            lateral_changes_.front() < in.t - 2.0 * config_.max_step_interval)) {
      lateral_changes_.pop_front();
    }
    // The sway of the step being taken, and after a step the closing step's swing and rise.
    if (std::abs(lat_vel_) > sway_abs_) {
      sway_abs_ = std::abs(lat_vel_);
      sway_sign_ = lat_vel_ > 0.0 ? 1.0 : -1.0;
    }
    if (in.t <= after_until_) {
      after_opposite_ = std::max(after_opposite_, -step_side_ * lat_vel_);
      after_vel_min_ = std::min(after_vel_min_, vel_);
      after_rise_ = std::max(after_rise_, vel_ - after_vel_min_);
      if (dt > 0.0) {
        after_turn_ += std::abs(in.yaw_rate) * dt;
        after_span_ += dt;
      }
    }
  }
  hvar_ = in.heading_variance;
  hvalid_ = hvalid_ && in.heading_valid;

  // The walk ended after a step of steady walking: the closing step, when the stop's
  // deceleration followed that step without a peak (see the header).
  if (closing_check_ && in.t - last_step_t_ > config_.max_step_interval) {
    closing_check_ = false;
    // Not while turning on the spot (see the header): the heading frame's forward velocity then
    // falls as the heading turns away from the motion, and its lateral velocity swings with the
    // rotation, with no closing step. Turning as for the pivot steps: the mean |yaw rate| over
    // the closing step's window at least turn_min_rate.
    const bool turning = after_span_ > 0.0 && after_turn_ / after_span_ >= config_.turn_min_rate;
    // The closing step's weight shift without a deep deceleration (see the header).
    const bool sway = config_.stop_sway_fraction > 0.0 &&
                      config_.method != StepMethod::VerticalAcceleration && sways_.size() >= 3 &&
                      step_side_ != 0.0 &&
                      after_opposite_ >= config_.stop_sway_fraction * sway_median_ &&
                      after_rise_ >= config_.min_amplitude_velocity;
    if ((stopDeceleration() || sway) && !turning && last_taken_ && periods_.size() >= 3) {
      const double running = medianOf(periods_);
      StepEvent e = *last_taken_;
      e.t = last_step_t_ + running;
      e.period = running;
      e.frequency = 1.0 / running;
      e.strength = strength_;
      e.vertical_p2p = std::isfinite(vmax_ - vmin_) ? vmax_ - vmin_ : 0.0;
      ++closing_steps_;
      closing_done_ = true;
      closing_inferred_t_ = in.t;
      dispatch(e, false, emitted);
    }
  }
  // A bout that ended before its cadence was known: its steps go out unchecked.
  if (in_start_ && in.t - last_step_t_ > config_.max_step_interval) flushStart(emitted);

  std::optional<StepEvent> out;
  bool bout_start = false;
  const bool use_vel = config_.method != StepMethod::VerticalAcceleration;
  const bool use_vert = config_.method != StepMethod::ForwardVelocity;
  std::optional<PeakCandidate> cands[2];
  if (use_vel) cands[0] = vel_tracker_.update(in.t, vel_, in.moving_index);
  if (use_vert) cands[1] = vert_tracker_.update(in.t, lp_, in.moving_index);
  PeakTracker* trackers[2] = {&vel_tracker_, &vert_tracker_};
  bool relocate = false;  // a return to rest moved to the closing step (see the header)
  auto take = [&](const PeakCandidate& c, int k) {
    trackers[k]->remember(c.amplitude);
    StepEvent e;
    e.t = c.t;
    double period = c.t - last_step_t_;
    bool steady = false;
    if (!(period <= config_.max_step_interval)) {
      bout_start = true;
      // First step of a bout: since the motion began, by the moving index or, when the forward
      // velocity rose earlier (the index notices a start late), by the velocity.
      double onset = motion_onset_t_;
      if (vel_onset_t_ < onset && c.t - vel_onset_t_ <= config_.max_step_interval) {
        onset = vel_onset_t_;
      }
      bout_onset_t_ = onset;
      period = std::clamp(c.t - onset, config_.min_step_interval, config_.max_step_interval);
    } else {
      // A pivot step in a turn that left no peak: an interval of about two running periods
      // while turning holds one unseen step, inferred half-way (see the header).
      const double span = in.t - feat_start_t_;
      const bool turning = span > 0.0 && turn_angle_ / span >= config_.turn_min_rate;
      const double running = periods_.size() >= 3 ? medianOf(periods_) : 0.0;
      if (relocate) {
        e.t = last_step_t_ + running;
        period = running;
        ++closing_steps_;
      } else if (config_.turn_fill_ratio > 0.0 && turning && running > 0.0 &&
                 period >= config_.turn_fill_ratio * running &&
                 period <= config_.turn_fill_max_ratio * running &&
                 periods_.back() <= config_.turn_steady_ratio * running &&
                 lateralSwingsUntil(c.t) >= 2) {
        period *= 0.5;
        StepEvent m;
        m.t = last_step_t_ + period;
        filled_ = m;
        periods_.push_back(period);
        if (periods_.size() > kHistory) periods_.pop_front();
        ++turn_filled_;
      }
      steady = periods_.size() >= 3;
      if (k == 0 && steady) {
        troughs_.push_back(trackers[k]->last_trough);
        if (troughs_.size() > kHistory) troughs_.pop_front();
      }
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
    e.amplitude = c.amplitude;
    if (filled_) {
      // The two steps share the interval's features: each gets half the strength.
      e.strength *= 0.5;
      const double t_mid = filled_->t;
      filled_ = e;
      filled_->t = t_mid;
    }
    last_step_t_ = c.t;
    vel_min_since_step_ = vel_;
    closing_check_ = steady && !relocate;
    // The closing step's sway (see the header): the side of this step's sway, the walking sway.
    step_side_ = sway_sign_;
    if (steady) {
      sways_.push_back(sway_abs_);
      if (sways_.size() > kHistory) sways_.pop_front();
      sway_median_ = medianOf(sways_);
    }
    after_opposite_ = 0.0;
    after_vel_min_ = vel_;
    after_rise_ = 0.0;
    after_turn_ = after_span_ = 0.0;
    after_until_ = steady ? in.t + 1.5 * medianOf(periods_) : in.t;
    closing_done_ = false;
    last_taken_ = e;
    resetFeatures(in.t);
    out = e;
  };
  for (int k = 0; k < 2; ++k) {
    const auto& c = cands[k];
    if (!c) continue;
    const bool moving_now = c->index_at_peak > 0.0 || in.moving_index > 0.0;
    const bool interval_ok = intervalAllows(c->t);
    // A peak whose top came before a closing step was inferred (confirmed only later, more than
    // max_step_interval after the last step) is that closing step, counted already.
    if (k == 0 && closing_done_ && c->t <= closing_inferred_t_) {
      ++slow_rejected_;
      continue;
    }
    // Standing still (see the header): the specific force hardly varied over the peak's last
    // half period, no push-off or heel strike: the filter's return to rest, as a slow peak.
    double activity = -1.0;
    bool resting = false;
    if (k == 0 && config_.rest_activity_fraction > 0.0 && periods_.size() >= 3) {
      activity = activityOver(c->t - 0.5 * medianOf(periods_));
      resting =
          activities_.size() >= 3 && activity < config_.rest_activity_fraction * activity_median_;
    }
    // A peak that fell slowly is the filter's return to rest after a stop, not a heel strike.
    const bool slow = k == 0 && config_.stop_slow_fraction > 0.0 && periods_.size() >= 3 &&
                      in.t - c->t > config_.stop_slow_fraction * medianOf(periods_);
    if ((slow || resting) && periods_.size() >= 3 && moving_now && interval_ok && !out) {
      // It comes about 2 / wc after the pelvis stopped (the high-pass step response's overshoot,
      // see the header): later than one running period and that after the last step, a step
      // (the closing one) was taken unseen in between and the peak is moved to it; otherwise it
      // would count the stop a second time.
      const double return_time = 2.0 / (2.0 * M_PI * config_.velocity_highpass_hz);
      const double since = c->t - last_step_t_;
      if (!closing_done_ && since > medianOf(periods_) + return_time &&
          since <= config_.max_step_interval) {
        relocate = true;
      } else {
        ++(slow ? slow_rejected_ : rest_rejected_);
        continue;
      }
    }
    if (!out && interval_ok && moving_now) {
      take(*c, k);
      if (activity >= 0.0 && periods_.size() >= 4 && !relocate) {
        activities_.push_back(activity);
        if (activities_.size() > kHistory) activities_.pop_front();
        activity_median_ = medianOf(activities_);
      }
      continue;
    }
    // The amplitude history also learns, when both signals run, from a signal's peaks that
    // merely duplicate an accepted step of the other.
    if (config_.method == StepMethod::Combined && moving_now) trackers[k]->remember(c->amplitude);
  }
  if (!out) return;
  if (filled_) {
    StepEvent m = *filled_;
    filled_.reset();
    dispatch(m, false, emitted);
  }
  dispatch(*out, bout_start, emitted);
}

void StepDetector::dispatch(const StepEvent& e, bool bout_start, std::vector<StepEvent>& emitted) {
  if (config_.start_cadence_fraction <= 0.0) {
    emit(e, emitted);
    return;
  }
  if (bout_start) {
    flushStart(emitted);  // (a previous bout's held steps; normally flushed on time already)
    in_start_ = true;
  }
  if (!in_start_) {
    emit(e, emitted);
    return;
  }
  held_.push_back(e);
  if (held_.size() >= kStartSteps) confirmStart(emitted);
}

std::optional<StepDetector::PeakCandidate> StepDetector::PeakTracker::update(double t, double s,
                                                                             double index) {
  double hyst = hysteresis_fraction * min_amplitude;
  if (!amplitudes.empty()) {
    hyst = std::max(hyst, hysteresis_fraction * relative_amplitude * median());
  }
  if (!init) {
    ext_val = s;
    ext_t = t;
    ext_index = index;
    seeking_peak = true;
    init = true;
    // The level the signal starts from (at rest: zero velocity) is the trough of the first half
    // oscillation: the first step from standing is a rise from rest to the first heel strike.
    last_trough = s;
    have_trough = true;
    return std::nullopt;
  }
  std::optional<PeakCandidate> out;
  if (seeking_peak) {
    if (s > ext_val) {
      ext_val = s;
      ext_t = t;
      ext_index = index;
    } else if (s < ext_val - hyst) {
      if (have_trough) {
        const double amplitude = ext_val - last_trough;
        double floor = min_amplitude;
        if (!amplitudes.empty()) floor = std::max(floor, relative_amplitude * median());
        if (amplitude >= floor) out = PeakCandidate{ext_t, amplitude, ext_index};
      }
      seeking_peak = false;
      ext_val = s;
      ext_t = t;
    }
  } else {
    if (s < ext_val) {
      ext_val = s;
      ext_t = t;
    } else if (s > ext_val + hyst) {
      last_trough = ext_val;
      have_trough = true;
      seeking_peak = true;
      ext_val = s;
      ext_t = t;
      ext_index = index;
    }
  }
  return out;
}

void StepDetector::PeakTracker::remember(double amplitude) {
  amplitudes.push_back(amplitude);
  if (amplitudes.size() > kHistory) amplitudes.pop_front();
  median_ = medianOfValues(amplitudes);  // cached: read every sample, changes once per step
}

double StepDetector::PeakTracker::median() const { return median_; }

void StepDetector::PeakTracker::resetOscillation() {
  init = false;
  have_trough = false;
  seeking_peak = true;
}

}  // namespace pdr_fusion
