// Every Config of the fusion components is validated here, and only here.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "pdr_fusion/attitude_filter.h"
#include "pdr_fusion/config_error.h"
#include "pdr_fusion/forward_axis_estimator.h"
#include "pdr_fusion/fusion_pipeline.h"
#include "pdr_fusion/heading_estimator.h"
#include "pdr_fusion/moving_detector.h"
#include "pdr_fusion/running_hard_iron.h"
#include "pdr_fusion/step_detector.h"

namespace pdr_fusion {
namespace {

// lo_open / hi_open: whether the bound itself is excluded.
void check(const std::string& name, double v, double lo, double hi, bool lo_open, bool hi_open) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  if (!ok) {
    std::ostringstream s;
    s << name << " = " << v << " is outside " << (lo_open ? '(' : '[') << lo << ", " << hi
      << (hi_open ? ')' : ']');
    throw ConfigError(s.str());
  }
}
void openClosed(const std::string& n, double v, double lo, double hi) {
  check(n, v, lo, hi, true, false);
}
void closed(const std::string& n, double v, double lo, double hi) {
  check(n, v, lo, hi, false, false);
}
// A rule that 0 turns off: 0, or within the range (the message says both).
void offOrCheck(const std::string& name, double v, double lo, double hi, bool lo_open,
                bool hi_open) {
  if (v == 0.0) return;
  try {
    check(name, v, lo, hi, lo_open, hi_open);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string(e.what()) + " (or 0 = off)");
  }
}

}  // namespace

void validate(const AttitudeConfig& c, const std::string& p) {
  openClosed(p + "crossover_hz", c.crossover_hz, 0.0, 10.0);
  openClosed(p + "damping", c.damping, 0.0, 5.0);
  openClosed(p + "accel_tolerance", c.accel_tolerance, 0.0, 50.0);
  closed(p + "gravity", c.gravity, 9.7, 9.9);
  closed(p + "init_samples", c.init_samples, 1, 10000);
  openClosed(p + "init_accel_tolerance", c.init_accel_tolerance, 0.0, 5.0);
  openClosed(p + "init_gyro_tolerance", c.init_gyro_tolerance, 0.0, 5.0);
  openClosed(p + "init_timeout", c.init_timeout, 0.0, 600.0);
  closed(p + "bias_confirm_time", c.bias_confirm_time, 0.0, 60.0);
  openClosed(p + "innovation_tolerance", c.innovation_tolerance, 0.0, 3.2);
  openClosed(p + "innovation_floor", c.innovation_floor, 0.0, 1.0);
  closed(p + "reference_window", c.reference_window, 0.0, 10.0);
  openClosed(p + "reference_turn_tolerance", c.reference_turn_tolerance, 0.0, 6.3);
}

void validate(const HeadingConfig& c, const std::string& p) {
  closed(p + "initial_yaw", c.initial_yaw, -M_PI, M_PI);
  closed(p + "gyro_noise_density", c.gyro_noise_density, 0.0, 1.0);
  closed(p + "bias_random_walk", c.bias_random_walk, 0.0, 1.0);
  openClosed(p + "initial_bias_sigma", c.initial_bias_sigma, 0.0, 1.0);
  openClosed(p + "bias_rate_threshold", c.bias_rate_threshold, 0.0, 1.0);
  openClosed(p + "bias_measurement_sigma", c.bias_measurement_sigma, 0.0, 1.0);
  closed(p + "stationary_hold", c.stationary_hold, 0.0, 60.0);
  closed(p + "step_quiet_time", c.step_quiet_time, 0.0, 60.0);
  closed(p + "bias_confirm_time", c.bias_confirm_time, 0.0, 60.0);
  closed(p + "mag_gain", c.mag_gain, 0.0, 10.0);
  if (c.mag_initial_yaw && !c.use_magnetometer) {
    throw ConfigError(p + "mag_initial_yaw = true needs " + p +
                      "use_magnetometer = true (the field is read only then)");
  }
  openClosed(p + "mag_norm_tolerance", c.mag_norm_tolerance, 0.0, 1.0);
  openClosed(p + "mag_dip_tolerance", c.mag_dip_tolerance, 0.0, 1.0);
  closed(p + "mag_declination", c.mag_declination, -M_PI, M_PI);
  if (c.mag_offset && !c.mag_offset->allFinite())
    throw ConfigError(p + "mag_offset must be 3 finite numbers");
  validate(c.mag_hard_iron_running, p + "mag_hard_iron_");
}

void validate(const MovingDetectorConfig& c, const std::string& p) {
  openClosed(p + "window", c.window, 0.0, 10.0);
  openClosed(p + "accel_std_threshold", c.accel_std_threshold, 0.0, 20.0);
  openClosed(p + "gyro_std_threshold", c.gyro_std_threshold, 0.0, 10.0);
}

void validate(const StepDetectorConfig& c, const std::string& p) {
  openClosed(p + "velocity_highpass_hz", c.velocity_highpass_hz, 0.0, 5.0);
  openClosed(p + "vertical_lowpass_hz", c.vertical_lowpass_hz, 0.0, 20.0);
  openClosed(p + "min_amplitude_velocity", c.min_amplitude_velocity, 0.0, 5.0);
  openClosed(p + "min_amplitude_vertical", c.min_amplitude_vertical, 0.0, 50.0);
  closed(p + "relative_amplitude", c.relative_amplitude, 0.0, 1.0);
  openClosed(p + "hysteresis_fraction", c.hysteresis_fraction, 0.0, 1.0);
  openClosed(p + "min_step_interval", c.min_step_interval, 0.0, 5.0);
  check(p + "max_step_interval", c.max_step_interval, c.min_step_interval, 10.0, true, false);
  check(p + "cadence_fraction", c.cadence_fraction, 0.0, 1.0, false, true);
  closed(p + "gravity", c.gravity, 9.7, 9.9);
  closed(p + "bridge_max_gap", c.bridge_max_gap, 0.0, 10.0);
  check(p + "start_cadence_fraction", c.start_cadence_fraction, 0.0, 1.0, false, true);
  check(p + "start_onset_fraction", c.start_onset_fraction, 0.0, 1.0, false, true);
  offOrCheck(p + "turn_fill_ratio", c.turn_fill_ratio, 1.0, 5.0, false, true);
  check(p + "turn_fill_max_ratio", c.turn_fill_max_ratio, std::max(1.0, c.turn_fill_ratio), 5.0,
        true, false);
  closed(p + "turn_steady_ratio", c.turn_steady_ratio, 1.0, 3.0);
  openClosed(p + "turn_min_rate", c.turn_min_rate, 0.0, 10.0);
  offOrCheck(p + "stop_slow_fraction", c.stop_slow_fraction, 0.3, 3.0, false, false);
  offOrCheck(p + "stop_trough_fraction", c.stop_trough_fraction, 0.0, 3.0, true, false);
  offOrCheck(p + "stop_sway_fraction", c.stop_sway_fraction, 0.0, 3.0, true, false);
  offOrCheck(p + "rest_activity_fraction", c.rest_activity_fraction, 0.0, 1.0, true, false);
}

void validate(const ForwardAxisConfig& c, const std::string& p) {
  openClosed(p + "highpass_hz", c.highpass_hz, 0.0, 5.0);
  closed(p + "window", c.window, 0.5, 20.0);
  closed(p + "min_windows", c.min_windows, 2, 1000);
  openClosed(p + "max_sigma", c.max_sigma, 0.0, 1.0);
  openClosed(p + "min_sign_score", c.min_sign_score, 0.0, 100.0);
  openClosed(p + "turn_tolerance", c.turn_tolerance, 0.0, 6.3);
  closed(p + "gravity", c.gravity, 9.7, 9.9);
}

void validate(const RunningHardIronConfig& c, const std::string& p) {
  openClosed(p + "forgetting_time", c.forgetting_time, 0.0, 1e6);
  check(p + "min_excitation", c.min_excitation, 0.0, 1.0, true, true);
  closed(p + "solve_interval", c.solve_interval, 0.0, 3600.0);
  closed(p + "prior_time", c.prior_time, 0.0, 1e6);
}

void validate(const PipelineConfig& c, const std::string& p, const std::string& separator) {
  validate(c.attitude, p + "attitude" + separator);
  validate(c.heading, p + "heading" + separator);
  validate(c.moving, p + "moving" + separator);
  validate(c.steps, p + "steps" + separator);
  validate(c.forward_estimate, p + "forward_estimate" + separator);
  openClosed(p + "forward_axis_tolerance", c.forward_axis_tolerance, 0.0, M_PI);
  openClosed(p + "max_gap", c.max_gap, 0.0, 60.0);
  openClosed(p + "tilt_sigma", c.tilt_sigma, 0.0, 1.0);
  if (!c.forward_axis.allFinite()) throw ConfigError(p + "forward_axis is not finite");
  // The calibration comes from its own parameters or file, which name themselves when loaded.
  if (!c.accel_calibration.isValid()) {
    throw ConfigError("accel_calibration is invalid (non-finite value or zero scale factor)");
  }
  if (!c.gyro_frame_rotation.allFinite() || c.gyro_frame_rotation.norm() > 0.5) {
    throw ConfigError(
        "gyro_frame_rotation must be a finite rotation vector below 0.5 rad (a fitted "
        "chip misalignment, not a mounting)");
  }
  if (!c.gyro_calibration.isValid()) {
    throw ConfigError("gyro_calibration is invalid (non-finite value or zero scale factor)");
  }
}

}  // namespace pdr_fusion
