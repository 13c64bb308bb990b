// Synthetic static and turntable recordings for the calibration tests: true quantities in SI
// units, distorted with SensorErrorModel::distort, plus Gaussian white noise (fixed seeds).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "pdr_fusion/calibration/calibration_types.h"
#include "pdr_fusion/sensor_error_model.h"

namespace pdr_fusion {
namespace calibration {
namespace testing {

constexpr double kG = 9.80665;

// Paper Table 1 (accelerometer) and Table 2 (gyroscope).
inline SensorErrorModel table1() {
  SensorErrorModel m;
  m.scale = {0.9968, 0.9991, 1.0025};
  m.bias = {0.0506, 0.0006, 0.0019};
  m.nonorthogonality = {-0.0207, 0.0004, -0.0505};
  return m;
}
inline SensorErrorModel table2() {
  SensorErrorModel m;
  m.scale = {1.0139, 0.9704, 1.0025};
  m.bias = {0.0506, 0.0021, 0.0006};
  m.nonorthogonality = {-0.0050, 0.0007, 0.0054};
  return m;
}

// Evenly spread unit vectors (Fibonacci sphere), n of them.
inline std::vector<Eigen::Vector3d> sphereDirections(int n) {
  std::vector<Eigen::Vector3d> d;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (i + 0.5) * 2.0 / n;
    const double r = std::sqrt(1.0 - z * z);
    d.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return d;
}

// Body attitude whose gravity reading (specific force, body frame) points along dir.
inline Eigen::Quaterniond attitudeFor(const Eigen::Vector3d& dir) {
  // Specific force at rest is +g up in the world; in the body it is R^T (0,0,g).
  return Eigen::Quaterniond::FromTwoVectors(dir.normalized(), Eigen::Vector3d::UnitZ());
}

// A continuous recording at rate hz: still start, then each pose held still for hold seconds,
// with a smooth rotation of move seconds between poses (constant axis, raised-cosine angle).
// Accelerometer and gyroscope sampled on one time base.
struct Recording {
  TriadSeries accel, gyro;
  std::vector<Eigen::Quaterniond> truth;  // body-to-world attitude per sample
};

inline Recording multiPoseRecording(const std::vector<Eigen::Vector3d>& gravity_dirs,
                                    const SensorErrorModel& accel_model,
                                    const SensorErrorModel& gyro_model, double accel_noise,
                                    double gyro_noise, unsigned seed, double hz = 100.0,
                                    double still_start = 20.0, double hold = 3.0,
                                    double move = 2.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  Recording rec;
  double t = 0.0;
  const double dt = 1.0 / hz;
  Eigen::Quaterniond q = attitudeFor(gravity_dirs.front());
  auto emit = [&](const Eigen::Vector3d& w_body, const Eigen::Vector3d& a_extra) {
    const Eigen::Vector3d f = q.conjugate() * Eigen::Vector3d(0, 0, kG) + a_extra;
    Eigen::Vector3d na(n01(rng), n01(rng), n01(rng)), ng(n01(rng), n01(rng), n01(rng));
    rec.accel.push_back({t, accel_model.distort(f) + accel_noise * na});
    rec.gyro.push_back({t, gyro_model.distort(w_body) + gyro_noise * ng});
    rec.truth.push_back(q);
    t += dt;
  };
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  for (int i = 0; i < std::lround(still_start * hz); ++i) emit(zero, zero);
  for (std::size_t p = 0; p < gravity_dirs.size(); ++p) {
    if (p > 0) {
      // Rotate from the current attitude to one with the next gravity direction, about a fixed
      // body axis, plus a twist about the vertical so the gyro's z sees rotation too.
      const Eigen::Quaterniond target =
          Eigen::AngleAxisd(0.7 * (p % 3 == 0 ? 1.0 : -1.0), Eigen::Vector3d::UnitZ()) *
          attitudeFor(gravity_dirs[p]);
      const Eigen::AngleAxisd rel(q.conjugate() * target);  // body frame
      const int steps = std::lround(move * hz);
      const Eigen::Quaterniond q0 = q;
      for (int k = 0; k < steps; ++k) {
        // Rate at this sample; attitude advanced exactly along the constant axis.
        const double s = (k + 0.5) / steps;
        const double theta = rel.angle() * 0.5 * (1.0 - std::cos(M_PI * (k * dt) / move));
        const double rate = rel.angle() * 0.5 * M_PI / move * std::sin(M_PI * (k * dt) / move);
        (void)s;
        q = q0 * Eigen::Quaterniond(Eigen::AngleAxisd(theta, rel.axis()));
        emit(rate * rel.axis(), zero);
      }
      q = target;
    }
    for (int i = 0; i < std::lround(hold * hz); ++i) emit(zero, zero);
  }
  return rec;
}

// A turntable recording: still start, then for each axis a spin-up, hold at rate, spin-down.
inline TriadSeries turntableRecording(const std::vector<Eigen::Vector3d>& axes, double rate,
                                      const SensorErrorModel& gyro_model, double noise,
                                      unsigned seed, double hz = 100.0, double still = 10.0,
                                      double hold = 4.0, double ramp = 1.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  TriadSeries out;
  double t = 0.0;
  auto emit = [&](const Eigen::Vector3d& w) {
    out.push_back(
        {t, gyro_model.distort(w) + noise * Eigen::Vector3d(n01(rng), n01(rng), n01(rng))});
    t += 1.0 / hz;
  };
  for (int i = 0; i < std::lround(still * hz); ++i) emit(Eigen::Vector3d::Zero());
  for (const Eigen::Vector3d& a : axes) {
    const Eigen::Vector3d u = a.normalized();
    const int nr = std::lround(ramp * hz);
    for (int i = 0; i < nr; ++i) emit(u * rate * i / nr);
    for (int i = 0; i < std::lround(hold * hz); ++i) emit(u * rate);
    for (int i = nr; i > 0; --i) emit(u * rate * i / nr);
    for (int i = 0; i < std::lround(1.0 * hz); ++i) emit(Eigen::Vector3d::Zero());
  }
  return out;
}

}  // namespace testing
}  // namespace calibration
}  // namespace pdr_fusion
