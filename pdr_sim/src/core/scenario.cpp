#include "pdr_sim/scenario.h"

#include <cmath>
#include <sstream>

namespace pdr_sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string bad(const std::string& field, double value, const std::string& allowed) {
  std::ostringstream os;
  os << field << " = " << value << " is out of range (" << allowed << ")";
  return os.str();
}

std::string validateBarometer(const BarometerParams& b) {
  if (!(b.rate > 0.0 && b.rate <= 200.0)) return bad("sensor.barometer.rate", b.rate, "0-200 Hz");
  if (!(b.noise_sd >= 0.0 && b.noise_sd <= 100.0)) {
    return bad("sensor.barometer.noise_sd", b.noise_sd, "0-100 Pa");
  }
  if (!(std::abs(b.offset) <= 2000.0)) return bad("sensor.barometer.offset", b.offset, "+-2000 Pa");
  if (!(std::abs(b.drift) <= 1000.0)) return bad("sensor.barometer.drift", b.drift, "+-1000 Pa/h");
  if (!(b.resolution >= 0.0 && b.resolution <= 100.0)) {
    return bad("sensor.barometer.resolution", b.resolution, "0-100 Pa");
  }
  if (!(b.reference_pressure >= 30000.0 && b.reference_pressure <= 110000.0)) {
    return bad("sensor.barometer.reference_pressure", b.reference_pressure, "30000-110000 Pa");
  }
  if (!(b.air_temperature > -50.0 && b.air_temperature < 60.0)) {
    return bad("sensor.barometer.air_temperature", b.air_temperature, "-50-60 degC");
  }
  return "";
}

}  // namespace

Mounting Mounting::waist(double pitch_tilt) {
  Mounting m;
  m.placement = Placement::kWaist;
  m.pitch = pitch_tilt;
  return m;
}

Mounting Mounting::handheld() {
  Mounting m;
  m.placement = Placement::kHandheld;
  m.yaw = -M_PI / 2.0;                             // device y forward, x to the right
  m.lever_arm = Eigen::Vector3d(0.30, 0.0, 0.35);  // in front of the chest
  return m;
}

SensorParams SensorParams::paperDefaults() {
  SensorParams p;
  p.accel.model.scale = {0.9968, 0.9991, 1.0025};
  p.accel.model.bias = {0.0506, 0.0006, 0.0019};
  p.accel.model.nonorthogonality = {-0.0207, 0.0004, -0.0505};
  p.accel.noise_sd = 0.03;  // MPU-6050: 400 ug/sqrt(Hz) over 50 Hz
  p.accel.bias_walk = 2e-4;
  p.accel.range = 4.0 * 9.80665;
  p.accel.resolution = 2.0 * p.accel.range / 65536.0;

  p.gyro.model.scale = {1.0139, 0.9704, 1.0025};
  p.gyro.model.bias = Eigen::Vector3d(0.0506, 0.0021, 0.0006) * kDeg;
  p.gyro.model.nonorthogonality = {-0.0050, 0.0007, 0.0054};
  p.gyro.noise_sd = 0.035 * kDeg;  // 0.005 deg/s/sqrt(Hz) over 50 Hz
  p.gyro.bias_walk = 2e-5;         // rad/s/sqrt(s)
  p.gyro.range = 500.0 * kDeg;
  p.gyro.resolution = 2.0 * p.gyro.range / 65536.0;
  return p;
}

SensorParams SensorParams::ideal() {
  SensorParams p;
  p.mag_noise_sd = 0.0;
  p.barometer.noise_sd = 0.0;  // (still off; a scenario turns it on)
  p.barometer.resolution = 0.0;
  return p;
}

std::string validate(const Scenario& sc) {
  const WalkerParams& w = sc.walker;
  if (!(w.height > 0.5 && w.height < 2.5)) return bad("walker.height", w.height, "0.5-2.5 m");
  if (!(w.leg_length >= 0.0 && w.leg_length < w.height)) {
    return bad("walker.leg_length", w.leg_length, "0 (from height) or less than the height");
  }
  if (!(w.length_sd >= 0.0 && w.length_sd <= 0.3))
    return bad("walker.length_sd", w.length_sd, "0-0.3");
  if (!(w.cadence_sd >= 0.0 && w.cadence_sd <= 0.3)) {
    return bad("walker.cadence_sd", w.cadence_sd, "0-0.3");
  }
  if (!(w.speed_oscillation >= 0.0 && w.speed_oscillation < 0.8)) {
    return bad("walker.speed_oscillation", w.speed_oscillation, "0-0.8");
  }
  if (!(w.vertical_gain >= 0.0 && w.vertical_gain <= 1.5)) {
    return bad("walker.vertical_gain", w.vertical_gain, "0-1.5");
  }
  if (!(w.heel_strike_accel >= 0.0 && w.heel_strike_accel <= 30.0)) {
    return bad("walker.heel_strike_accel", w.heel_strike_accel, "0-30 m/s^2");
  }
  if (!(w.heel_strike_accel_per_speed >= 0.0 && w.heel_strike_accel_per_speed <= 30.0)) {
    return bad("walker.heel_strike_accel_per_speed", w.heel_strike_accel_per_speed,
               "0-30 m/s^2 per m/s");
  }
  if (!(w.heel_strike_width > 0.005 && w.heel_strike_width <= 0.2)) {
    return bad("walker.heel_strike_width", w.heel_strike_width, "0.005-0.2 s");
  }
  if (!(w.heel_strike_braking >= 0.0 && w.heel_strike_braking <= 2.0)) {
    return bad("walker.heel_strike_braking", w.heel_strike_braking, "0-2");
  }
  if (!(w.turn_rate > 0.1 && w.turn_rate < 10.0))
    return bad("walker.turn_rate", w.turn_rate, "0.1-10 rad/s");
  if (!(sc.sensor.rate >= 10.0 && sc.sensor.rate <= 2000.0)) {
    return bad("sensor.rate", sc.sensor.rate, "10-2000 Hz");
  }
  std::string baro = validateBarometer(sc.sensor.barometer);
  if (!baro.empty()) return baro;
  if (!sc.sensor.accel.model.isValid()) return "sensor.accel model has a zero scale or a NaN";
  if (!sc.sensor.gyro.model.isValid()) return "sensor.gyro model has a zero scale or a NaN";
  if (!(sc.still_before >= 0.0 && sc.still_before <= kMaxDuration))
    return bad("still_before", sc.still_before, "0-86400 s");
  if (!(sc.still_after >= 0.0 && sc.still_after <= kMaxDuration))
    return bad("still_after", sc.still_after, "0-86400 s");
  if (!(sc.start_time > 0.0)) return bad("start_time", sc.start_time, "> 0 s");
  if (sc.route.empty() && sc.poses.empty()) return "neither a route nor poses are given";
  if (!sc.poses.empty()) {
    if (!(sc.hold > 0.0)) return bad("hold", sc.hold, "> 0 s");
    if (!(sc.move > 0.0)) return bad("move", sc.move, "> 0 s");
    return "";
  }
  if (!(sc.step_length > 0.1 && sc.step_length < 2.0)) {
    return bad("step_length", sc.step_length, "0.1-2 m");
  }
  if (!(sc.cadence > 0.5 && sc.cadence < 4.0)) return bad("cadence", sc.cadence, "0.5-4 steps/s");
  if (!(sc.fillet_radius >= 0.0)) return bad("fillet_radius", sc.fillet_radius, ">= 0 m");
  if (!(std::abs(sc.start_z) <= 1000.0)) return bad("start_z", sc.start_z, "+-1000 m");
  Eigen::Vector2d from = sc.start;
  double from_z = sc.start_z;
  for (size_t i = 0; i < sc.route.size(); ++i) {
    const Waypoint& wp = sc.route[i];
    const std::string where = "route[" + std::to_string(i) + "]";
    if (!wp.to.allFinite()) return where + " has a non-finite coordinate";
    if ((wp.to - from).norm() < 0.05) return where + " is less than 5 cm from the point before it";
    const double leg_steps =
        (wp.to - from).norm() / (wp.step_length > 0.0 ? wp.step_length : sc.step_length);
    if (!(leg_steps <= kMaxLegSteps)) {
      std::ostringstream os;
      os << where << " is " << (wp.to - from).norm() << " m from the point before it: " << leg_steps
         << " steps, more than " << kMaxLegSteps << " in one leg";
      return os.str();
    }
    if (wp.step_length != 0.0 && !(wp.step_length > 0.1 && wp.step_length < 2.0)) {
      return bad(where + ".step_length", wp.step_length, "0.1-2 m");
    }
    if (wp.cadence != 0.0 && !(wp.cadence > 0.5 && wp.cadence < 4.0)) {
      return bad(where + ".cadence", wp.cadence, "0.5-4 steps/s");
    }
    if (!(wp.stop >= 0.0)) return bad(where + ".stop", wp.stop, ">= 0 s");
    if (wp.z) {
      if (!(std::abs(*wp.z) <= 1000.0)) return bad(where + ".z", *wp.z, "+-1000 m");
      const double run = (wp.to - from).norm();
      const double rise = std::abs(*wp.z - from_z);
      if (rise > kMaxStairSlope * run) {
        std::ostringstream os;
        os << where << ".z = " << *wp.z << " climbs " << rise << " m over " << run
           << " m of the leg: rise/run " << rise / run << " is steeper than stairs (at most "
           << kMaxStairSlope << ")";
        return os.str();
      }
      from_z = *wp.z;
    }
    from = wp.to;
  }
  if (sc.repeat && (sc.route.back().to - sc.start).norm() > 1e-6) {
    return "repeat needs a closed route: the last waypoint must equal the start";
  }
  if (sc.repeat && std::abs(from_z - sc.start_z) > 1e-9) {
    return "repeat needs a closed route: the last waypoint's z must equal start_z";
  }
  if (!(sc.duration >= 0.0 && sc.duration <= kMaxDuration))
    return bad("duration", sc.duration, "0-86400 s");
  return "";
}

}  // namespace pdr_sim
