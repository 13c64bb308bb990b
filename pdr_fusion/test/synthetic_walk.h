// Synthetic IMU signals for the tests: a walker standing, then walking with one forward and one
// vertical acceleration oscillation per step, optionally turning; the sensor mounted with a fixed
// tilt. Specific force and body rates follow from the world motion exactly.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "pdr_fusion/attitude_filter.h"
#include "pdr_fusion/fusion_pipeline.h"

namespace pdr_fusion {
namespace test {

struct WalkSpec {
  double rate = 100.0;          // [Hz]
  double stand = 3.0;           // [s] still at start
  double walk = 20.0;           // [s]
  double stand_end = 2.0;       // [s]
  double step_frequency = 1.8;  // [Hz]
  double forward_amp = 1.5;     // [m/s^2]
  double vertical_amp = 2.0;    // [m/s^2]
  // [rad] the forward oscillation's phase lead over the vertical one: 0 (in phase) carries no
  // inverted-pendulum sign (ForwardAxisEstimator refuses it); pi/2 is the pendulum (fastest
  // where lowest).
  double forward_phase = 0.0;
  double turn_start = 1e9;     // [s] since walking began
  double turn_duration = 2.0;  // [s]
  double turn_angle = M_PI;    // [rad], CCW
  double initial_heading = 0.0;
  Eigen::Quaterniond mount = quaternionFromEuler(0.3, -1.0, 0.0);  // body -> walker level frame
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
  double g = 9.80665;
};

inline double headingAt(const WalkSpec& s, double tw) {
  if (tw <= s.turn_start) return s.initial_heading;
  const double u = std::min(1.0, (tw - s.turn_start) / s.turn_duration);
  return s.initial_heading + s.turn_angle * u;
}

inline std::vector<ImuSample> makeWalk(const WalkSpec& s, int* expected_steps = nullptr) {
  std::vector<ImuSample> out;
  const double total = s.stand + s.walk + s.stand_end;
  const int n = static_cast<int>(total * s.rate);
  for (int i = 0; i < n; ++i) {
    const double t = i / s.rate;
    const double tw = t - s.stand;
    const bool walking = tw >= 0.0 && tw < s.walk;
    const double psi = headingAt(s, tw);
    const double rate = (tw > s.turn_start && tw < s.turn_start + s.turn_duration)
                            ? s.turn_angle / s.turn_duration
                            : 0.0;
    Eigen::Vector3d a_world = Eigen::Vector3d::Zero();
    if (walking) {
      const double ph = 2.0 * M_PI * s.step_frequency * tw;
      a_world = Eigen::Vector3d(std::cos(psi), std::sin(psi), 0.0) * s.forward_amp *
                    std::sin(ph + s.forward_phase) +
                Eigen::Vector3d(0, 0, s.vertical_amp * std::sin(ph));
    }
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ())) * s.mount;
    ImuSample x;
    x.t = t;
    x.accel = q.conjugate() * (a_world + Eigen::Vector3d(0, 0, s.g));
    x.gyro = q.conjugate() * Eigen::Vector3d(0, 0, rate) + s.gyro_bias;
    out.push_back(x);
  }
  if (expected_steps) *expected_steps = static_cast<int>(std::floor(s.walk * s.step_frequency));
  return out;
}

}  // namespace test
}  // namespace pdr_fusion
