// The fusion pipeline shared by the nodes and the offline runner:
//   calibration (SensorErrorModel::correct) -> attitude (second-order complementary filter)
//   -> heading (Euler kinematics, stationary bias learning, optional magnetometer)
//   -> moving index -> step detector (features).
// Input: time t [s] (any monotonic time base), accelerometer [m/s^2, with gravity, sensor axes],
// optional gyro [rad/s] and magnetometer [any unit]. Output per sample: orientation (body to ENU
// world), heading and its variance, moving index, forward velocity, and a StepEvent when a step
// ends.
// Mounting frame: at initialisation the body's tilt q_mount (body -> "level" frame, no yaw) is
// frozen; heading is integrated for the level frame (q = q_level * q_mount), whose roll and pitch
// stay small while walking, so the Euler kinematics are well conditioned for any mounting tilt
// (a waist sensor with its x axis near vertical would be in gimbal lock otherwise).
// The walker's heading frame: forward = the body axis `forward_axis` (waist: the paper's module
// has +x forward; handheld, phone flat in front: +y) projected on the horizontal at
// initialisation and carried by the level frame. Walking heading = ENU yaw of that direction.
// Without a gyroscope the yaw is not observable: the tilt alone is used, yaw stays 0 and every
// heading is flagged invalid (steps are still counted). Robustness: samples with NaN/inf accel/gyro
// (or t) are skipped and counted (a bad magnetometer reading only drops the magnetometer); dt == 0
// or dt > max_gap resets the integrators (step velocity, moving window) instead of producing a jump
// (steps inside a gap while walking are inferred from the cadence, see StepDetector::bridgeGap);
// time going backwards resets all filters. ROS-free.
// The magnetometer's hard-iron offset, removed from the field that the heading (aiding, start
// heading) and the steps' field_yaw read: one known beforehand (heading.mag_offset), or with
// heading.mag_hard_iron running the estimate of a RunningHardIron per pipeline (started from
// heading.mag_offset when given), fed every sample with a field and a gyro (its orientation, the
// field as measured); until that is known the field is read as measured or not at all
// (heading.mag_hard_iron_before). Each solve that knows it sets the heading's field reference
// (norm, dip) to the fitted world field's. process() turns the fit's world frame with every yaw
// change the magnetometer makes to the heading; processOriented() cannot see those in the given
// orientation but as a one-sample turn about the vertical beyond what the gyro gives (a late
// magnetic start heading; the slow pull of aiding is left to the forgetting). Reset with the
// rest.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pdr_fusion/attitude_filter.h"
#include "pdr_fusion/forward_axis_estimator.h"
#include "pdr_fusion/heading_estimator.h"
#include "pdr_fusion/moving_detector.h"
#include "pdr_fusion/running_hard_iron.h"
#include "pdr_fusion/sensor_error_model.h"
#include "pdr_fusion/step_detector.h"
#include "pdr_fusion/step_field.h"

namespace pdr_fusion {

enum class Placement { Waist, Handheld };

// "waist" / "handheld"; throws ConfigError naming `parameter` otherwise.
Placement placementFromString(const std::string& s, const std::string& parameter = "placement");
StepMethod stepMethodFromString(const std::string& s, const std::string& parameter = "method");
const char* toString(Placement p);
const char* toString(StepMethod m);

struct PipelineConfig {
  AttitudeConfig attitude;
  HeadingConfig heading;
  MovingDetectorConfig moving;
  StepDetectorConfig steps;
  Placement placement = Placement::Waist;
  // Body axis whose horizontal projection is the walking direction; zero = the placement's
  // default (waist +x, handheld +y). Must not be vertical while walking.
  Eigen::Vector3d forward_axis = Eigen::Vector3d::Zero();
  // The forward axis estimated from the walk (ForwardAxisEstimator; its gravity is steps.gravity)
  // and the guard: once it is known, forwardAxisMismatch() reports the angle between it and the
  // configured axis, flagged beyond forward_axis_tolerance [rad] (0, pi].
  ForwardAxisConfig forward_estimate;
  double forward_axis_tolerance = 0.35;
  // forward_axis "auto": the forward axis is the estimate, from the sample it is first known on
  // (then fixed; forward_axis is ignored). Before that the walking direction is not known:
  // heading_valid = false, and the steps come from the vertical acceleration (which needs no
  // forward axis). The configured step method takes over at the first rest after the lock (no
  // step for steps.max_step_interval and the moving index <= 0), so that no walk is cut in two
  // detectors; step indices go on.
  bool forward_axis_auto = false;
  SensorErrorModel accel_calibration = SensorErrorModel::identity();  // raw -> m/s^2
  SensorErrorModel gyro_calibration = SensorErrorModel::identity();   // raw -> rad/s
  // Rotation vector [rad] from the accelerometer's frame to the gyro's (pdr_calibrate's
  // frame_rotation): the corrected rate w_g is used as C^T w_g in the accelerometer's frame.
  Eigen::Vector3d gyro_frame_rotation = Eigen::Vector3d::Zero();
  double max_gap = 0.5;      // [s] (0, 60]: longer gaps reset the integrators
  double tilt_sigma = 0.02;  // [rad] (0, 1]: roll/pitch standard deviation reported
};

// The defaults for a placement; settings given explicitly go on top of them. Waist: the
// paper's (forward-velocity steps). Handheld (a phone held flat in front): steps from the
// vertical acceleration, since the phone's forward velocity follows the hand and arm (1.31
// steps/s over the site-1 phone walks against 1.63 from the body's vertical bounce, which
// reaches a flat phone whole), and the attitude starts after 1 s instead of 3 s (phone
// recordings start walking, and the mean specific force over about two steps is gravity's
// direction to a few degrees for a flat phone).
PipelineConfig pipelineDefaults(Placement placement);

struct ImuSample {
  double t = 0.0;
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> gyro;
  std::optional<Eigen::Vector3d> mag;
};

// An already oriented sample (imu/data): orientation body to ENU world.
struct OrientedSample {
  double t = 0.0;
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // [m/s^2] calibrated, body
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // [rad/s] calibrated, body
  bool has_gyro = true;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  double yaw_variance = 0.0;  // [rad^2]
  bool heading_valid = true;
  std::optional<Eigen::Vector3d> mag;  // body frame, any unit: only the steps' field_yaw uses it
};

struct PipelineOutput {
  // Every member has its initialiser below. The constructor is user-provided (defaulted after
  // this declaration) so that a value-initialised output (std::optional::emplace()) is not
  // zero-filled first and then initialised again.
  PipelineOutput();
  bool initialised = false;  // false until the attitude has its first still samples
  double t = 0.0;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body to ENU (unit)
  // ZYX Euler angles of `orientation` [rad], computed when asked (inverse trigonometry is a
  // good part of a sample's cost, and the nodes publish the quaternion).
  Eigen::Vector3d euler() const;  // (roll, pitch, yaw)
  double roll() const;
  double pitch() const;
  double yaw() const;
  double unwrapped_yaw = 0.0;                                        // [rad]
  Eigen::Matrix3d orientation_covariance = Eigen::Matrix3d::Zero();  // [rad^2] roll,pitch,yaw
  // Walking heading: ENU yaw of the forward axis [rad] (computed when asked) and its unit
  // vector (cos, sin).
  double walkingHeading() const;
  Eigen::Vector2d walking_direction = Eigen::Vector2d::UnitX();
  bool heading_valid = false;
  double moving_index = -1.0;
  double forward_velocity = 0.0;  // [m/s] band-limited (or LP vertical accel for that method)
  bool stationary = false;        // bias learning active
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // calibrated
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // calibrated, bias removed
  std::vector<StepEvent> steps;  // usually none or one; several when a data gap was bridged
};

inline PipelineOutput::PipelineOutput() = default;

struct PipelineCounters {
  std::uint64_t samples = 0;         // accepted
  std::uint64_t non_finite = 0;      // skipped: NaN/inf in t, accel or gyro
  std::uint64_t non_finite_mag = 0;  // magnetometer dropped
  std::uint64_t zero_dt = 0;         // duplicate stamps (integrators reset)
  std::uint64_t gaps = 0;            // dt > max_gap (integrators reset)
  std::uint64_t time_backwards = 0;  // full resets
  std::uint64_t steps = 0;
  std::uint64_t bridged_steps = 0;  // inferred inside data gaps
};

class FusionPipeline {
 public:
  explicit FusionPipeline(const PipelineConfig& config);  // throws ConfigError
  // Raw sample through the whole chain. Returns nullopt for a skipped sample.
  std::optional<PipelineOutput> process(const ImuSample& sample);
  // Oriented sample (the step node's input): moving index and steps only.
  std::optional<PipelineOutput> processOriented(const OrientedSample& sample);
  // End of the input (offline runs): the steps still held at the start of a walking bout (see
  // StepDetector) are returned and counted.
  std::vector<StepEvent> finish();
  void reset();

  const PipelineCounters& counters() const { return counters_; }
  const PipelineConfig& config() const { return config_; }
  const AttitudeFilter& attitude() const { return attitude_; }
  const HeadingEstimator& heading() const { return heading_; }
  // The running hard-iron estimate (heading.mag_hard_iron running; unused otherwise).
  const RunningHardIron& hardIron() const { return hard_iron_; }
  const Eigen::Vector3d& forwardAxis() const { return forward_axis_; }
  // The forward axis estimated from the walk so far (runs on every sample after the attitude's
  // initialisation; independent of the configured axis and of the steps).
  const ForwardAxisEstimator& forwardAxisEstimator() const { return forward_estimator_; }
  // Once the estimate is known: the angle [rad] between the horizontal projections of the
  // configured forward axis and the estimate; nullopt before.
  std::optional<double> forwardAxisMismatch() const;
  // forwardAxisMismatch() > config().forward_axis_tolerance.
  bool forwardAxisMismatched() const;
  // When mismatched: "forward axis (x, y, z) is A deg from the axis the walk shows (x, y, z)";
  // empty otherwise. The estimate's state in one line (for diagnostics): forwardAxisState().
  std::string forwardAxisWarning() const;
  std::string forwardAxisState() const;
  // forward_axis_auto: whether the estimate has been taken, and the time of the sample it was.
  bool forwardAxisLocked() const { return locked_; }
  double forwardAxisLockTime() const { return lock_time_; }
  // The step detector's method in use: config().steps.method, except under forward_axis_auto
  // until the switch at the first rest after the lock (vertical_acceleration).
  StepMethod activeStepMethod() const {
    return config_.forward_axis_auto && (!locked_ || switch_pending_)
               ? StepMethod::VerticalAcceleration
               : config_.steps.method;
  }
  // True when the forward axis was (nearly) vertical at initialisation: walking heading unusable.
  bool forwardAxisDegenerate() const { return forward_degenerate_; }

 private:
  // Sets dt to use (0 for a reset sample); returns false to drop the sample. Steps inferred in a
  // bridged gap go to `bridged`. (No std::optional<double> return: it came back through memory
  // as two narrow stores read by one wide load, a stall on every sample.)
  bool advanceTime(double t, double& dt, std::vector<StepEvent>& bridged);
  // The cases but the common one: the first sample, time backwards, a duplicate stamp, a gap.
  bool advanceTimeIrregular(double t, double& dt, std::vector<StepEvent>& bridged);
  // The start of process() and processOriented(): false (drop the sample) for a non-finite one
  // (counted) or one that advanceTime drops; otherwise the sample is counted and dt set.
  bool admitSample(bool finite, double t, double& dt, std::vector<StepEvent>& bridged);
  // Moving index and steps. q: the output orientation (body to ENU). The step detector's
  // accelerations along, across and up the walking direction are taken in a frame that shares
  // the world's z axis, the world itself or the world turned about z by minus the heading (the
  // tilt frame, which does not wait for the heading): f_frame is the specific force [m/s^2] in
  // that frame, forward_frame the walking direction there (horizontal unit vector), yaw_rate
  // the world-z rate [rad/s].
  void stepStage(double t, double dt, const Eigen::Vector3d& accel, const Eigen::Vector3d& gyro,
                 bool has_gyro, const Eigen::Quaterniond& q, const Eigen::Vector3d& f_frame,
                 const Eigen::Vector3d& forward_frame, double yaw_rate, double yaw_var,
                 bool heading_valid, const std::optional<Eigen::Vector3d>& mag,
                 PipelineOutput& out);
  // forward_axis_auto: takes the estimate once known; the steps' detector is switched at the
  // next rest (switchDetector; its held steps go to `out`).
  void lockForwardAxis(double t);
  void switchDetector(std::vector<StepEvent>& out);
  // The field its consumers read (heading.mag_offset, mag_hard_iron): `raw` itself, or the offset
  // removed (held in `corrected`), or empty while waiting for the estimate.
  const std::optional<Eigen::Vector3d>& consumedField(
      const std::optional<Eigen::Vector3d>& raw, std::optional<Eigen::Vector3d>& corrected) const;
  // A sample (orientation q, raw field) into the running estimate; a solve that knows the
  // offset sets the heading's field reference.
  void addToHardIron(double t, const Eigen::Quaterniond& q, const Eigen::Vector3d& mag);
  // field_yaw of steps[from...] (StepField over each step's period).
  void labelField(std::vector<StepEvent>& steps, std::size_t from) const;

  PipelineConfig config_;
  Eigen::Matrix3d gyro_to_accel_frame_;  // C^T of gyro_frame_rotation
  double tilt_variance_;                 // tilt_sigma^2 [rad^2]
  // No calibration or frame rotation configured: those steps are skipped (they are exact
  // identities then).
  bool accel_identity_ = false, gyro_identity_ = false, gyro_frame_identity_ = false;
  Eigen::Vector3d forward_axis_;
  AttitudeFilter attitude_;
  HeadingEstimator heading_;
  RunningHardIron hard_iron_;
  bool running_hard_iron_ = false;
  // processOriented: the last orientation, for turns of the heading source's yaw frame; a
  // one-sample turn beyond kFrameTurn [rad] is one.
  static constexpr double kFrameTurn = 0.1;
  bool have_oriented_q_ = false;
  Eigen::Quaterniond oriented_q_ = Eigen::Quaterniond::Identity();
  MovingDetector moving_;
  StepDetector steps_;
  StepField field_;
  ForwardAxisEstimator forward_estimator_;
  bool locked_ = false;  // forward_axis_auto: the estimate taken
  double lock_time_ = 0.0;
  bool switch_pending_ = false;     // locked, the detector to be switched at the next rest
  std::uint32_t index_offset_ = 0;  // steps of the detector before the switch
  PipelineCounters counters_;
  bool have_t_ = false;
  double last_t_ = 0.0;
  double still_time_ = 0.0;
  Eigen::Vector3d last_forward_ = Eigen::Vector3d::UnitX();
  bool have_mount_ = false;
  bool forward_degenerate_ = false;
  Eigen::Quaterniond q_mount_ = Eigen::Quaterniond::Identity();  // body -> level frame
  Eigen::Matrix3d mount_matrix_ = Eigen::Matrix3d::Identity();   // the same as a matrix
  Eigen::Vector3d forward_level_ = Eigen::Vector3d::UnitX();     // horizontal, level frame
  // The heading's gyro bias (level frame) and the same in body axes, recomputed when it changes.
  Eigen::Vector3d bias_level_ = Eigen::Vector3d::Zero(), bias_body_ = Eigen::Vector3d::Zero();
};

}  // namespace pdr_fusion
