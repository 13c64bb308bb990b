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
// The gravity reference while walking (reference_window > 0, a gyro, `still` false): f above is
// not the sample's own specific force but the world-frame specific force averaged over the last
// reference_window seconds, mean(q_i f_i), as the current estimate sees those samples. The mean
// of the world acceleration over a window is (v(t) - v(t - W)) / W: in steady walking the
// pelvis' velocity is periodic (the forward speed swings by +-25 % within every step, the heel
// strike brakes and pushes with zero net change of velocity), so the mean is gravity to within
// the velocity swing over W, whereas each sample's f leans by 0.1 rad per 1 m/s^2. A
// sample-by-sample trust (|f|, the gate) is correlated with that acceleration (the heel strike's
// braking comes with its vertical push, where |f| is largest and the weight smallest) and
// rectifies it into a steady tilt error (half a degree of pitch on the simulator's 60 and 90 cm
// walks); the mean has no such correlation. Its weight is the |f| trust of the mean (|mean|
// against g; no innovation gate: a real tilt error, e.g. after a turn with a slightly misaligned
// gyro, is corrected at the full rate), zero while the window's two ends are not the same steady
// state: from a start (`still` became false) until W later, and across a turn (the gyro's
// world-z angle changed by reference_turn_tolerance or more within the window; linear ramp): a
// walker turning a 90-degree corner changes the velocity by 1.4 times the speed. While still,
// the sample itself is the reference, with the innovation gate (a start the motion index has
// not noticed yet). The samples are stored as Q_i f_i dt with Q the gyro integral alone and
// q = C Q (C the corrections so far), so a correction applies at once to the whole window (no
// feedback delay); a gyro error shows in the mean with a delay of W / 2. Without a gyro, or with
// reference_window = 0, each sample is used on its own (with the gate, as while still).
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

#include "pdr_fusion/sliding_window.h"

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
  double innovation_tolerance = 0.05;     // [rad] (0, 3.2]: |e| at which the gate reaches its floor
  double innovation_floor = 0.1;          // [-] (0, 1]: weight left beyond it (1 = no gate)
  double reference_window = 2.0;          // [s] [0, 10]: gravity reference averaged over this
                                          //  long (see above; 0 = each sample on its own)
  double reference_turn_tolerance = 0.3;  // [rad] (0, 6.3]: turn within the window at which
                                          //  the window gets no weight (linear ramp)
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
  // Adds the sample's specific force in the frame of the gyro integral Q (see above; the world
  // frame is C times it) to the reference window and drops the samples older than the window.
  void pushToWindow(const Eigen::Vector3d& f_q, double dt);
  // q <- exp(world_rotation / 2) * q (a correction about a world axis).
  // Per-sample tilt error e (body axes) of the unit specific force, setting last_weight_.
  Eigen::Vector3d correction(const Eigen::Vector3d& f_hat, double norm, bool has_gyro);
  // The bias integral's step with the body-axes tilt error e (see above).
  void updateBias(const Eigen::Vector3d& e, double dt, bool still);
  struct WindowEntry {
    double t, dt;       // [s] filter clock at the end of the sample, its length
    double yaw;         // [rad] integral of the world-z rate up to the sample
    Eigen::Vector3d y;  // [m/s] specific force times dt in the gyro integral's frame
  };

  AttitudeConfig config_;
  double kp_, ki_;
  double inv_accel_tolerance_, inv_turn_tolerance_;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();  // in use: confirmed + provisional
  Eigen::Vector3d bias_confirmed_ = Eigen::Vector3d::Zero();
  // Provisional increments in two batches of bias_confirm_time: the older batch is confirmed
  // when the newer one completes while still.
  Eigen::Vector3d batch_old_ = Eigen::Vector3d::Zero(), batch_new_ = Eigen::Vector3d::Zero();
  double batch_age_ = 0.0;
  bool provisional_dropped_ = false;  // moving, the batches zero and bias_ = bias_confirmed_
  bool initialised_ = false;
  bool init_while_moving_ = false;
  Eigen::Vector3d init_sum_ = Eigen::Vector3d::Zero();
  int init_count_ = 0;
  Eigen::Vector3d any_sum_ = Eigen::Vector3d::Zero();
  int any_count_ = 0;
  double waited_ = 0.0;
  double last_weight_ = 0.0;
  // Reference window: q = C * Q with Q the gyro integral alone and C the corrections, so the
  // window's samples are stored as Q f dt (unchanged by later corrections) and seen through C.
  Eigen::Quaterniond q_gyro_ = Eigen::Quaterniond::Identity();  // Q
  Eigen::Quaterniond q_corr_ = Eigen::Quaterniond::Identity();  // C
  SlidingWindow<WindowEntry> window_;
  Eigen::Vector3d window_sum_ = Eigen::Vector3d::Zero();  // sum of y, gyro frame
  double clock_ = 0.0, window_time_ = 0.0;
  double yaw_integral_ = 0.0;  // [rad] of the world-z rate (the window's turn)
  bool was_still_ = true;
  double start_ = -1e300;  // [s] clock when `still` last became false
};

// Tilt-only quaternion Ry(pitch) Rx(roll) (yaw 0), and ZYX composition Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Quaterniond quaternionFromEuler(double roll, double pitch, double yaw);
// ZYX Euler angles (roll, pitch, yaw) of a body-to-world quaternion.
Eigen::Vector3d eulerFromQuaternion(const Eigen::Quaterniond& q);
// Roll and pitch only (the same values as eulerFromQuaternion's x and y).
Eigen::Vector2d tiltFromQuaternion(const Eigen::Quaterniond& q);

}  // namespace pdr_fusion
