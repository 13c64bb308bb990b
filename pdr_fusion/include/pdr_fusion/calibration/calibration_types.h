// Shared types of the calibration fitting: raw triad samples, static intervals, errors and the
// result type every calibration step returns (a value or a plain-language error, never a throw).
// ROS-free.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace pdr_fusion {
namespace calibration {

// One reading of a sensor triad: time [s] and the raw value in the sensor's own units
// (counts, g, deg/s, m/s^2 ... whatever it gives).
struct TriadSample {
  double t = 0.0;
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
};
using TriadSeries = std::vector<TriadSample>;

// A still part of a recording: samples [begin, end) of the series it was found in.
struct StaticInterval {
  std::size_t begin = 0;
  std::size_t end = 0;
  double t_begin = 0.0;                                // [s]
  double t_end = 0.0;                                  // [s]
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();      // raw units
  Eigen::Vector3d variance = Eigen::Vector3d::Zero();  // raw units^2, per axis
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  std::size_t size() const { return end - begin; }
};

// Mean, variance and range of series[begin, end).
StaticInterval summarizeInterval(const TriadSeries& series, std::size_t begin, std::size_t end);

enum class CalibrationErrorCode {
  kBadConfig,           // a configuration value out of its range
  kNonFinite,           // NaN or infinity in the input
  kTooFewSamples,       // the recording is too short for the requested windows
  kNoStillStart,        // the initial still part is not still
  kTooFewIntervals,     // fewer static intervals / rotations than parameters
  kTooFewOrientations,  // intervals repeat the same few orientations
  kPoorSpread,          // orientations do not constrain every parameter (condition number)
  kSaturated,           // too many intervals rejected for saturation
  kMismatchedSeries,    // accelerometer and gyroscope series do not share time stamps
  kNotConverged,        // the solver did not reach a usable minimum
  kBadFile,             // a recording or calibration file is missing, unreadable or malformed
};

struct CalibrationError {
  CalibrationErrorCode code = CalibrationErrorCode::kBadConfig;
  std::string message;  // plain language, says what is missing and what is needed
};

// Either a value or a CalibrationError (C++17 has no std::expected).
template <typename T>
class Outcome {
 public:
  Outcome(T value) : data_(std::move(value)) {}                 // NOLINT: implicit by design
  Outcome(CalibrationError error) : data_(std::move(error)) {}  // NOLINT
  bool ok() const { return std::holds_alternative<T>(data_); }
  explicit operator bool() const { return ok(); }
  const T& value() const { return std::get<T>(data_); }
  T& value() { return std::get<T>(data_); }
  const CalibrationError& error() const { return std::get<CalibrationError>(data_); }

 private:
  std::variant<T, CalibrationError> data_;
};

inline CalibrationError makeError(CalibrationErrorCode code, std::string message) {
  return CalibrationError{code, std::move(message)};
}

// The index and axis of the first non-finite value, as an error, or nothing.
bool findNonFinite(const TriadSeries& series, const std::string& what, CalibrationError* error);

enum class RobustLoss { kNone, kHuber, kCauchy };

// Reported by long fits after each solver iteration (the tool draws a progress line with it).
struct FitProgress {
  int irls_round = 0;  // reweighting round, from 1
  int iteration = 0;   // solver iteration within the round
  double cost = 0.0;   // half the weighted sum of squared residuals
};

}  // namespace calibration
}  // namespace pdr_fusion
