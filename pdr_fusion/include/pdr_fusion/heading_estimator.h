// Heading (ENU yaw, 0 = east, counter-clockwise positive) by integrating the body rates through
// the ZYX Euler kinematics with the estimated roll and pitch:
//   yaw_dot = (sin(roll) * wy + cos(roll) * wz) / cos(pitch),   w = gyro - bias,
// not gyro z alone (the sensor may be mounted tilted). The gyro bias (all three axes) is learned
// while stationary: the caller says when (moving index below zero for `stationary_hold` seconds,
// no step recently, and the rate itself below `bias_rate_threshold`, so a slow steady turn is not
// taken for bias). A scalar Kalman filter per axis averages the bias; its variance feeds the
// heading variance. A motion detector needs a moment to notice a start (a gait initiation turns
// the pelvis slowly at first), so a stationary sample is provisional for bias_confirm_time: it
// updates the bias only once it is that old with learning uninterrupted since; when learning stops
// first, the provisional samples are dropped and the yaw increments held meanwhile are added back
// (the start of the motion is not lost). While learning the yaw is held: standing still it does
// not change.
//
//   var_yaw grows by gyro_noise_density^2 * dt (angle random walk) and by the bias uncertainty
//   (coupled 2-state covariance of [yaw, bias_z_equivalent]); var_bias by bias_random_walk^2 * dt.
// Optional magnetometer aiding (off by default: indoor fields are disturbed): a tilt-compensated
// magnetic heading pulls the yaw with gain mag_gain [1/s] only while |m| and the dip angle stay
// within tolerance of the reference learned at the first accepted sample. With mag_initial_yaw
// the first accepted sample sets the yaw (an absolute heading from the start).
// ROS-free; SI units.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "pdr_fusion/running_hard_iron.h"
#include "pdr_fusion/sliding_window.h"

namespace pdr_fusion {

// The magnetometer's hard-iron offset removed from the field before it is read (by
// FusionPipeline, for the heading's aiding and start heading and the steps' field_yaw): none,
// or the running estimate (RunningHardIron, running_hard_iron.h).
enum class MagHardIron { None, Running };
// Until the running estimate is known: the field read as measured, or not read at all (the
// magnetic start heading and aiding wait, the steps' field_yaw is NaN).
enum class MagHardIronBefore { Uncorrected, Wait };
// "none" / "running", "uncorrected" / "wait"; throw ConfigError naming `parameter` otherwise.
MagHardIron magHardIronFromString(const std::string& s,
                                  const std::string& parameter = "heading.mag_hard_iron");
MagHardIronBefore magHardIronBeforeFromString(
    const std::string& s, const std::string& parameter = "heading.mag_hard_iron_before");
const char* toString(MagHardIron m);
const char* toString(MagHardIronBefore m);

struct HeadingConfig {
  double initial_yaw = 0.0;              // [rad] [-pi, pi]: heading at start (no absolute ref.)
  double gyro_noise_density = 0.002;     // [rad/s/sqrt(Hz)] [0, 1]: angle random walk
  double bias_random_walk = 1e-5;        // [rad/s^2/sqrt(Hz)] [0, 1]: bias drift
  double initial_bias_sigma = 0.01;      // [rad/s] (0, 1]: bias uncertainty before learning
  double bias_rate_threshold = 0.05;     // [rad/s] (0, 1]: |gyro - bias| above this: no learning
  double bias_measurement_sigma = 0.01;  // [rad/s] (0, 1]: one stationary sample's noise
  double stationary_hold = 1.0;          // [s] [0, 60]: moving index <= 0 this long first
  double step_quiet_time = 1.5;          // [s] [0, 60]: and no step for this long
  double bias_confirm_time = 2.0;        // [s] [0, 60]: provisional learning (0 = at once); two
                                         //  moving-detector windows: its index lags a slow
                                         //  start by up to one window
  bool use_magnetometer = false;
  double mag_gain = 0.05;           // [1/s] [0, 10]: pull towards the magnetic heading (0 = none,
                                    //  with mag_initial_yaw: the field sets the start only)
  double mag_norm_tolerance = 0.1;  // [-] (0, 1]: relative | |m| - reference | allowed
  double mag_dip_tolerance = 0.1;   // [rad] (0, 1]: dip angle deviation allowed
  double mag_declination = 0.0;     // [rad] [-pi, pi]: true = magnetic + declination
  // The yaw starts at the first accepted magnetic heading instead of initial_yaw (and again
  // after reset()): the heading is then absolute (ENU yaw from magnetic north plus declination)
  // from the first sample on, rather than relative to the start. Needs use_magnetometer.
  bool mag_initial_yaw = false;
  // The hard-iron offset (see MagHardIron; used by FusionPipeline, not by this estimator). Its
  // parameters: mag_hard_iron_forgetting_time, _min_excitation, _solve_interval, _prior_time.
  // mag_offset: an offset known beforehand (device frame, the field's unit: a phone's, fitted on
  // an earlier walk): with mag_hard_iron none it is taken from every reading, with running it is
  // the estimate's start (RunningHardIron's prior). Absent: none known.
  std::optional<Eigen::Vector3d> mag_offset;
  MagHardIron mag_hard_iron = MagHardIron::None;
  MagHardIronBefore mag_hard_iron_before = MagHardIronBefore::Uncorrected;
  RunningHardIronConfig mag_hard_iron_running;
};

class HeadingEstimator {
 public:
  explicit HeadingEstimator(const HeadingConfig& config);  // throws ConfigError

  // One sample: dt [s], bias-uncorrected gyro [rad/s, body], the current roll and pitch [rad],
  // `stationary` as decided by the caller (see above). Returns the yaw [rad, wrapped to (-pi,pi]].
  double update(double dt, const Eigen::Vector3d& gyro, double roll, double pitch, bool stationary);
  // The same with the tilt given as sin(roll), cos(roll), cos(pitch) (saves the trigonometry).
  double update(double dt, const Eigen::Vector3d& gyro, double sin_roll, double cos_roll,
                double cos_pitch, bool stationary);
  // The same with 1 / cos(pitch) given as well (the pipeline has it already: no second
  // division); inv_cos_pitch must be 1.0 / cos_pitch wherever |cos_pitch| > 1e-3.
  double update(double dt, const Eigen::Vector3d& gyro, double sin_roll, double cos_roll,
                double cos_pitch, double inv_cos_pitch, bool stationary);
  // The same with the tilt as the level frame's R21 = cos(pitch) sin(roll) and R22 = cos(pitch)
  // cos(roll) (R = Rz Ry Rx), with cos(pitch) = |(R21, R22)| and 1 / cos(pitch) for the
  // variance: the rate does not wait for the square root (the pipeline's form).
  double updateFromLevelRow(double dt, const Eigen::Vector3d& gyro, double r21, double r22,
                            double cos_pitch, double inv_cos_pitch, bool stationary);
  // Magnetometer sample [any unit, body axes] taken at the same roll and pitch. Returns whether
  // it was accepted (false when aiding is off or the field is disturbed).
  bool updateMagnetometer(double dt, const Eigen::Vector3d& mag, double roll, double pitch);
  // The field's reference norm and dip [rad] (otherwise learned at the first accepted sample):
  // set when the field's hard-iron offset is removed from then on (the world field's norm and
  // dip from the fit).
  void setMagReference(double norm, double dip);
  // Restart the yaw integral (keeps the learned bias).
  void reset();

  double yaw() const;                           // [rad] wrapped
  double unwrappedYaw() const { return yaw_; }  // [rad] continuous since start
  double yawVariance() const { return p_yy_; }  // [rad^2]
  const Eigen::Vector3d& gyroBias() const { return bias_; }
  double biasVariance() const { return p_bb_; }  // [rad^2/s^2], per axis
  bool learning() const { return learning_; }
  std::uint64_t magAccepted() const { return mag_accepted_; }
  bool magAligned() const { return mag_aligned_; }  // the yaw was set by the field
  std::uint64_t magRejected() const { return mag_rejected_; }
  std::uint64_t gimbalLockSamples() const { return gimbal_lock_; }

 private:
  // A stationary sample not yet used for the bias (see above).
  struct Provisional {
    Eigen::Vector3d gyro;  // [rad/s] raw rate
    double t;              // [s] since the estimator started
    double dt;             // [s]
    double held_yaw;       // [rad] yaw increment held
  };
  // One update with the yaw rate (a w_y + b w_z) scale of the bias-free rate w [rad/s] (the
  // two public forms: sin(roll), cos(roll), 1 / cos(pitch) or R21, R22, 1 / cos^2(pitch)); the
  // yaw is held at gimbal lock, |cos(pitch)| <= 1e-3.
  double advance(double dt, const Eigen::Vector3d& gyro, double a, double b, double scale,
                 double cos_pitch, double inv_cos_pitch, bool stationary);
  void learnFrom(const Eigen::Vector3d& gyro);  // one Kalman update of the bias
  void dropProvisional(double gain);
  // Propagation of the [yaw, bias] covariance over dt at the rate gain 1 / |cos(pitch)|.
  void propagate(double dt, double gain);

  HeadingConfig config_;
  // Squares of the noise densities (products with them are evaluated in the same order as
  // when written out with the config's values).
  double noise_density2_, bias_random_walk2_;
  SlidingWindow<Provisional> provisional_;  // oldest first
  double clock_ = 0.0;                      // [s] sum of the dt seen
  double yaw_;
  double p_yy_ = 0.0, p_yb_ = 0.0, p_bb_;
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  bool learning_ = false;
  bool have_mag_ref_ = false;
  bool mag_aligned_ = false;  // mag_initial_yaw done
  double mag_ref_norm_ = 0.0, mag_ref_dip_ = 0.0;
  std::uint64_t mag_accepted_ = 0, mag_rejected_ = 0, gimbal_lock_ = 0;
};

double wrapAngleSlow(double a);      // wrapAngle outside [-pi, pi)
inline double wrapAngle(double a) {  // to [-pi, pi)
  if (a >= -M_PI && a < M_PI) return a;
  // One turn off (the unwrapped yaw after a U-turn: every sample from then on): the same
  // operations as wrapAngleSlow's with its whole number of turns 1 or -1, without its floor (a
  // libm call on baseline x86-64). Bit for bit the same result.
  if (a >= -2.0 * M_PI && a <= 2.0 * M_PI) {
    a += a > 0.0 ? -2.0 * M_PI : 2.0 * M_PI;
    return a >= M_PI ? a - 2.0 * M_PI : a;
  }
  return wrapAngleSlow(a);
}

}  // namespace pdr_fusion
