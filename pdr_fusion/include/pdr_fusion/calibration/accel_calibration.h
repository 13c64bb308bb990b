// Scalar calibration of an accelerometer triad against the magnitude of gravity (paper sec. 2.3):
// at rest the corrected reading u = T^-1 K^-1 (y - b) has norm g whatever the orientation, so nine
// or more distinct still orientations determine the nine parameters of SensorErrorModel.
// Non-linear least squares (Levenberg-Marquardt) with a robust loss by iteratively reweighted
// least squares, so a pose that was not quite still cannot pull the fit. ROS-free.
#pragma once

#include <functional>
#include <optional>

#include "pdr_fusion/calibration/calibration_types.h"
#include "pdr_fusion/calibration/static_detector.h"
#include "pdr_fusion/sensor_error_model.h"

namespace pdr_fusion {
namespace calibration {

// Settings of the robust, iteratively reweighted Levenberg-Marquardt fit.
struct RobustFitConfig {
  RobustLoss loss = RobustLoss::kHuber;
  // Tuning constant in units of the robust residual scale (1.4826 MAD): 1.345 (Huber) and 2.385
  // (Cauchy) give 95% efficiency on Gaussian residuals.
  double tuning = 1.345;
  int max_reweighting_rounds = 20;
  int max_function_evaluations = 2000;               // per round
  std::function<void(const FitProgress&)> progress;  // optional
};

struct AccelCalibrationConfig {
  double gravity = 9.80665;          // [m/s^2] local magnitude of gravity
  std::size_t min_orientations = 9;  // distinct orientations needed (nine parameters)
  double distinct_angle_deg = 10.0;  // orientations closer than this count as one
  double max_condition = 1000.0;     // spread check: see checkOrientationSpread
  std::size_t min_samples_per_interval = 20;
  // Raw readings at or beyond these limits are saturated (optional; counts of a 16-bit ADC are
  // 0 and 65535). Intervals that touch them, or with an axis stuck at one value while the others
  // vary, are left out and counted.
  std::optional<double> saturation_low;
  std::optional<double> saturation_high;
  RobustFitConfig fit;
};

// The figures of one interval (or rotation) before and after calibration.
struct IntervalResidual {
  std::size_t index = 0;  // into the intervals given
  double t_begin = 0.0;
  double t_end = 0.0;
  double error_before = 0.0;  // |u| - reference, SI units, with the "before" model
  double error_after = 0.0;   // |u| - reference, SI units, with the fitted model
  double weight = 1.0;        // final robust weight (1 = fully trusted)
};

// The result of fitting one triad.
struct TriadCalibration {
  SensorErrorModel model;
  Eigen::Vector3d scale_stddev = Eigen::Vector3d::Zero();
  Eigen::Vector3d bias_stddev = Eigen::Vector3d::Zero();
  Eigen::Vector3d nonorthogonality_stddev = Eigen::Vector3d::Zero();
  double reference = 0.0;            // g [m/s^2] or table rate [rad/s]; 0 for turntable-free
  double residual_rms_before = 0.0;  // SI units (m/s^2, rad/s, or rad for turntable-free)
  double residual_rms_after = 0.0;
  // What "before" means: "identity" when the input already is in SI units (the raw sensor as it
  // comes), otherwise "scale and bias only" (an axis-aligned ellipsoid, the start of the fit).
  std::string before_reference;
  std::size_t intervals_used = 0;
  std::size_t intervals_rejected = 0;  // saturated intervals left out
  std::vector<std::string> notes;      // what was left out and why
  std::vector<IntervalResidual> per_interval;
  int iterations = 0;  // solver iterations over all reweighting rounds
  // Turntable-free gyro only, when fitted: rotation vector [rad] of the gyroscope's frame against
  // the accelerometer's body frame; the rate in the body frame is C^T correct(y), C = exp(rho).
  Eigen::Vector3d frame_rotation = Eigen::Vector3d::Zero();
  Eigen::Vector3d frame_rotation_stddev = Eigen::Vector3d::Zero();
};

// Checks of the input, in this order, each with its own error: kNonFinite, kTooFewIntervals,
// kSaturated, kTooFewOrientations ("5 distinct orientations; need 9 spread over the sphere"),
// kPoorSpread.
Outcome<TriadCalibration> calibrateAccelerometer(const std::vector<StaticInterval>& intervals,
                                                 const AccelCalibrationConfig& config);

// Detects the static intervals of a continuous recording and fits; as IMU-TK, tries the
// detector's threshold multipliers 2..10 and keeps the fit with the lowest residual among those
// that pass the checks. The detection actually used is stored in *detection when given.
Outcome<TriadCalibration> calibrateAccelerometerFromRecording(const TriadSeries& series,
                                                              const StaticDetectorConfig& detector,
                                                              const AccelCalibrationConfig& config,
                                                              StaticDetection* detection = nullptr);

// Counts the distinct directions among the given vectors (greedy clustering at angle_deg).
std::size_t countDistinctDirections(const std::vector<Eigen::Vector3d>& directions,
                                    double angle_deg, bool sign_invariant);

// Condition number of the ellipsoid-fit design: rows [dx^2, dy^2, dz^2, dxdy, dxdz, dydz, dx, dy,
// dz, 1] of the unit directions (ratio of the largest to the ninth singular value; the tenth is
// zero for points on one ellipsoid). Infinite when the directions cannot determine nine
// parameters, e.g. all on one circle of the sphere.
double accelSpreadCondition(const std::vector<Eigen::Vector3d>& directions);

// The norm error |correct(y)| - reference of each mean.
std::vector<double> normErrors(const SensorErrorModel& model,
                               const std::vector<Eigen::Vector3d>& means, double reference);

}  // namespace calibration
}  // namespace pdr_fusion
