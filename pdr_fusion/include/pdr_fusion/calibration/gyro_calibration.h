// Gyroscope triad calibration (paper sec. 2.4), three ways:
// - bias from a still interval (the mean reading at rest);
// - turntable: with the bias known, six or more rotations at a known constant rate about
//   different sensor axes; the norm of the corrected rate equals the table's, which fixes the
//   scale factors and non-orthogonality angles (six parameters), as in the paper;
// - turntable-free (the IMU-TK method, Tedaldi et al. 2014): between consecutive still poses,
//   integrate the corrected gyroscope and require that it rotates the first pose's gravity
//   direction (from the calibrated accelerometer) onto the next pose's.
// ROS-free; rates in rad/s after correction, raw readings in the sensor's units.
#pragma once

#include <cmath>

#include "pdr_fusion/calibration/accel_calibration.h"

namespace pdr_fusion {
namespace calibration {

struct GyroBiasEstimate {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();    // raw units
  Eigen::Vector3d stddev = Eigen::Vector3d::Zero();  // of the mean, raw units
  double noise_variance = 0.0;  // |per-axis variance| of single samples, raw units^2
  StaticInterval interval;
};

// Mean of the still interval. Errors: kNonFinite, kTooFewSamples (fewer than 10 samples).
Outcome<GyroBiasEstimate> estimateGyroBias(const TriadSeries& gyro, const StaticInterval& still);
// Same, on the first still_duration seconds of the recording.
Outcome<GyroBiasEstimate> estimateGyroBias(const TriadSeries& gyro, double still_duration);

struct GyroTurntableConfig {
  double rate = 300.0 * M_PI / 180.0;    // [rad/s] the table's constant rate (paper: 300 deg/s)
  double initial_still_duration = 10.0;  // [s] still start, for the bias
  std::size_t min_rotations = 6;         // distinct rotation axes needed (six parameters)
  double distinct_angle_deg = 10.0;      // axes closer than this (either sign) count as one
  double max_condition = 1000.0;         // spread check: see gyroSpreadCondition
  // Constant-rate segments: window variance below variance_multiplier times the still noise
  // and rate at least min_rate_fraction of the table's (in raw units: of the largest segment).
  double window_duration = 0.5;  // [s]
  double variance_multiplier = 10.0;
  double min_rate_fraction = 0.5;
  double min_segment_duration = 1.0;  // [s]
  RobustFitConfig fit;
};

// Constant-rate segments of a turntable recording. Errors: kNonFinite, kBadConfig.
Outcome<std::vector<StaticInterval>> detectConstantRateSegments(const TriadSeries& gyro,
                                                                const GyroBiasEstimate& bias,
                                                                const GyroTurntableConfig& config);

// Fits scale and non-orthogonality with the bias fixed. Checks: kTooFewIntervals,
// kTooFewOrientations ("4 distinct rotation axes; need 6 ..."), kPoorSpread.
Outcome<TriadCalibration> calibrateGyroTurntable(const std::vector<StaticInterval>& segments,
                                                 const GyroBiasEstimate& bias,
                                                 const GyroTurntableConfig& config);

// Bias from the still start, segments found automatically, then the fit.
Outcome<TriadCalibration> calibrateGyroTurntableFromRecording(
    const TriadSeries& gyro, const GyroTurntableConfig& config,
    std::vector<StaticInterval>* segments = nullptr);

// Condition number of the design [dx^2, dy^2, dz^2, 2dxdy, 2dxdz, 2dydz] of unit rotation axes
// (largest over smallest singular value): infinite when the axes cannot fix six parameters.
double gyroSpreadCondition(const std::vector<Eigen::Vector3d>& axes);

struct GyroPosesConfig {
  std::size_t min_pose_pairs = 6;  // consecutive still-pose pairs with a rotation between them
  double min_rotation_deg = 10.0;  // pairs rotated less than this (raw estimate) are not used
  // Starting scale [raw units per rad/s]; 0 = search it (isotropic, log grid then golden section).
  double initial_scale = 0.0;
  // Also fit the bias (9 parameters) instead of keeping the still-start estimate.
  bool fit_bias = false;
  // Also fit the rotation between the accelerometer's body frame and the gyroscope's triangular
  // frame (3 more parameters; the model's T fixes the gyro's x axis, a real gyro chip is also
  // slightly rotated against the accelerometer). Reported in TriadCalibration::frame_rotation.
  bool fit_frame_rotation = false;
  // Raw gyro readings at or beyond these limits are saturated: a pose pair whose rotation reaches
  // them cannot be integrated and is left out (counted in intervals_rejected, named in notes).
  std::optional<double> saturation_low;
  std::optional<double> saturation_high;
  RobustFitConfig fit;
};

// Turntable-free calibration. gyro and accel share time stamps (one sample each per instant);
// intervals are the still poses found on the accelerometer, accel_model its calibration, bias the
// gyro bias (e.g. from the still start). Residual: angle between predicted and measured gravity
// direction of each pose pair [rad]. Errors: kMismatchedSeries, kNonFinite, kTooFewIntervals,
// kPoorSpread, kNotConverged.
Outcome<TriadCalibration> calibrateGyroFromPoses(const TriadSeries& gyro, const TriadSeries& accel,
                                                 const std::vector<StaticInterval>& intervals,
                                                 const SensorErrorModel& accel_model,
                                                 const GyroBiasEstimate& bias,
                                                 const GyroPosesConfig& config);

// Rotation of the body over gyro[begin, end) with the corrected rates of model (trapezoidal rate
// between samples, exact exponential per step): returns R with v_end = R^T v_begin for a vector
// fixed in the world and expressed in the body frame.
Eigen::Matrix3d integrateGyro(const TriadSeries& gyro, std::size_t begin, std::size_t end,
                              const SensorErrorModel& model);

}  // namespace calibration
}  // namespace pdr_fusion
