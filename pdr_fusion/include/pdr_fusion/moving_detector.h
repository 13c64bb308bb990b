// Moving-detection index (Lai et al. 2015, Figure 10): from the standard deviations of the
// accelerometer norm and of the gyro norm over a sliding time window,
//   index = max(std(|f|) / accel_std_threshold, std(|w|) / gyro_std_threshold) - 1,
// so index > 0 means moving and index <= 0 still. Without a gyroscope only the accelerometer
// term counts. ROS-free; SI units.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "pdr_fusion/sliding_window.h"

namespace pdr_fusion {

struct MovingDetectorConfig {
  double window = 1.0;               // [s] (0, 10]: about two steps
  double accel_std_threshold = 0.3;  // [m/s^2] (0, 20]
  double gyro_std_threshold = 0.1;   // [rad/s] (0, 10]
};

class MovingDetector {
 public:
  explicit MovingDetector(const MovingDetectorConfig& config);  // throws ConfigError
  // Adds a sample at time t [s]; returns the index. has_gyro = false ignores `gyro`.
  double update(double t, const Eigen::Vector3d& accel, const Eigen::Vector3d& gyro, bool has_gyro);
  void reset();
  double index() const { return index_; }
  double lastAccelNorm() const { return last_a_; }  // |accel| of the last update [m/s^2]
  bool moving() const { return index_ > 0.0; }

 private:
  struct Entry {
    double t, a, w;
  };
  MovingDetectorConfig config_;
  double inv_accel_threshold2_, inv_gyro_threshold2_;  // 1 / the squares of the std thresholds
  SlidingWindow<Entry> window_;                        // the window's samples, oldest first
  double sa_ = 0, saa_ = 0, sw_ = 0, sww_ = 0;         // running sums (offset by the first sample)
  double a0_ = 0, w0_ = 0;
  std::size_t inv_n_count_ = 0;  // the window size whose reciprocal inv_n_ holds (0: none)
  double inv_n_ = 0.0;
  double last_a_ = 0.0;
  bool have_offset_ = false;
  double index_ = -1.0;
};

}  // namespace pdr_fusion
