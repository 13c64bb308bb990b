// Roll and pitch by a second-order complementary filter (Aggarwal et al. 2006, as used by
// Lai et al. 2015, section 3.1).
//
// Frames: body = the IMU's own axes; world = ENU (x east, y north, z up). The orientation
// quaternion q rotates body vectors into the world: v_world = q * v_body. At rest the
// accelerometer measures the specific force f_body = q^-1 * (0, 0, +g).
//
// Filter: the gyro's angles pass a high-pass and the accelerometer's tilt a low-pass whose sum is
// one (complementary). Written in the feedback form on the gravity direction (so it works at any
// mounting tilt, e.g. a sensor pitched 60 degrees):
//   e      = f_hat x v_hat          (tilt error, body frame; |e| ~ angle for small errors)
//   w      = accelerometer trust in [0, 1], 1 at |f| = g, 0 at | |f| - g | >= accel_tolerance,
//            times the innovation gate max(innovation_floor, 1 - |e| / innovation_tolerance):
//            the walker's own horizontal acceleration (a gait initiation, a stop, a turn) turns
//            f away from the gyro-carried gravity at once, a tilt error builds up only slowly;
//            the floor lets a large error (initialised while moving) still converge, slower
//   b_dot  = -ki * w * e            (integral term: learns a constant gyro bias)
//   omega  = gyro - b + kp * w * e  (proportional term)
//   q_dot  = 1/2 q (0, omega)
// discretised as a gyro prediction followed by the correction with the same sample's e.
// Linearised per tilt axis this is theta = s^2/(s^2+kp s+ki) * (gyro/s) + (kp s+ki)/(s^2+kp s+ki)
// * theta_acc: second order, with kp = 2 zeta wn, ki = wn^2, wn = 2 pi crossover_hz. The integral
// term makes the steady tilt error zero for a constant gyro bias.
// Bias learning only while still: while the walker moves, e is dominated by linear acceleration
// (one starting step adds a velocity of ~1 m/s, an apparent tilt of ~0.1 rad for a second) and the
// integral would wind up to a false bias of degrees per second within a step. The caller says
// whether the sample is still (the pipeline: moving index <= 0); learning is held while moving,
// and because a motion detector needs a moment to notice a start, the integral's increments are
// kept provisional for bias_confirm_time and dropped when motion is reported within that time
// (they act on the estimate meanwhile, so the filter's dynamics at rest are unchanged).
// Initialised from the mean of the first `init_samples` consecutive still accelerometer samples.
// ROS-free; SI units; time in seconds.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>

namespace pdr_fusion {

struct AttitudeConfig {
  double crossover_hz = 0.1;     // [Hz] (0, 10]: crossover of the high-/low-pass pair
  double damping = 0.707;        // [-] (0, 5]: zeta of the second-order error dynamics
  double accel_tolerance = 3.0;  // [m/s^2] (0, 50]: | |f| - g | at which the accelerometer gets
                                 //  no weight (linear ramp from full weight at |f| = g)
  double gravity = 9.80665;      // [m/s^2] [9.7, 9.9]
  int init_samples = 50;         // [1, 10000]: consecutive still samples averaged at start
  double init_accel_tolerance = 0.5;  // [m/s^2] (0, 5]: still = | |f| - g | below this ...
  double init_gyro_tolerance = 0.2;   // [rad/s] (0, 5]: ... and |gyro| below this
  double init_timeout = 3.0;          // [s] (0, 600]: initialise from whatever came after this long
  double bias_confirm_time = 1.0;     // [s] [0, 60]: see above (0 = increments final at once)
  double innovation_tolerance = 0.05;  // [rad] (0, 3.2]: |e| at which the gate reaches its floor
  double innovation_floor = 0.1;       // [-] (0, 1]: weight left beyond it (1 = no gate)
};

class AttitudeFilter {
 public:
  explicit AttitudeFilter(const AttitudeConfig& config);  // throws ConfigError

  // One sample: dt [s] since the previous one (ignored for the first), accel [m/s^2] specific
  // force in body axes, gyro [rad/s] (pass zero for an accelerometer-only device).
  // Returns true once initialised.
  // still = false: the walker is moving; the bias integral is held and its increments of the
  // last bias_confirm_time are dropped (see above).
  // has_gyro = false (accelerometer-only device, gyro zero): no innovation gate (nothing
  // carries gravity between samples but the accelerometer itself).
  bool update(double dt, const Eigen::Vector3d& accel, const Eigen::Vector3d& gyro,
              bool still = true, bool has_gyro = true);
  void reset();

  bool initialised() const { return initialised_; }
  bool initialisedWhileMoving() const { return init_while_moving_; }
  // Full filter quaternion (body to world); its yaw is arbitrary (free gyro integral).
  const Eigen::Quaterniond& quaternion() const { return q_; }
  // ZYX Euler angles of the tilt [rad]: R = Rz(yaw) Ry(pitch) Rx(roll).
  double roll() const;
  double pitch() const;
  // Learned gyro bias [rad/s] (horizontal components only are observable from gravity).
  const Eigen::Vector3d& gyroBias() const { return bias_; }
  // Accelerometer weight used in the last update, [0, 1].
  double accelWeight() const { return last_weight_; }
  const AttitudeConfig& config() const { return config_; }

 private:
  void initialiseFrom(const Eigen::Vector3d& mean_accel);

  AttitudeConfig config_;
  double kp_, ki_;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();  // in use: confirmed + provisional
  Eigen::Vector3d bias_confirmed_ = Eigen::Vector3d::Zero();
  // Provisional increments in two batches of bias_confirm_time: the older batch is confirmed
  // when the newer one completes while still.
  Eigen::Vector3d batch_old_ = Eigen::Vector3d::Zero(), batch_new_ = Eigen::Vector3d::Zero();
  double batch_age_ = 0.0;
  bool initialised_ = false;
  bool init_while_moving_ = false;
  Eigen::Vector3d init_sum_ = Eigen::Vector3d::Zero();
  int init_count_ = 0;
  Eigen::Vector3d any_sum_ = Eigen::Vector3d::Zero();
  int any_count_ = 0;
  double waited_ = 0.0;
  double last_weight_ = 0.0;
};

// Tilt-only quaternion Ry(pitch) Rx(roll) (yaw 0), and ZYX composition Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Quaterniond quaternionFromEuler(double roll, double pitch, double yaw);
// ZYX Euler angles (roll, pitch, yaw) of a body-to-world quaternion.
Eigen::Vector3d eulerFromQuaternion(const Eigen::Quaterniond& q);
// Roll and pitch only (the same values as eulerFromQuaternion's x and y).
Eigen::Vector2d tiltFromQuaternion(const Eigen::Quaterniond& q);

}  // namespace pdr_fusion
