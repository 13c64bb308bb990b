#include "pdr_fusion/fusion_pipeline.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "pdr_fusion/config_error.h"
#include "pdr_fusion/sin_cos.h"

namespace pdr_fusion {

Placement placementFromString(const std::string& s, const std::string& parameter) {
  if (s == "waist") return Placement::Waist;
  if (s == "handheld") return Placement::Handheld;
  throw ConfigError(parameter + " = '" + s + "' is not one of: waist, handheld");
}

StepMethod stepMethodFromString(const std::string& s, const std::string& parameter) {
  if (s == "forward_velocity") return StepMethod::ForwardVelocity;
  if (s == "vertical_acceleration") return StepMethod::VerticalAcceleration;
  if (s == "combined") return StepMethod::Combined;
  throw ConfigError(parameter + " = '" + s +
                    "' is not one of: forward_velocity, vertical_acceleration, combined");
}

const char* toString(Placement p) { return p == Placement::Waist ? "waist" : "handheld"; }

PipelineConfig pipelineDefaults(Placement placement) {
  PipelineConfig c;
  c.placement = placement;
  if (placement == Placement::Handheld) {
    c.steps.method = StepMethod::VerticalAcceleration;
    c.attitude.init_timeout = 1.0;
  }
  return c;
}
const char* toString(StepMethod m) {
  switch (m) {
    case StepMethod::ForwardVelocity:
      return "forward_velocity";
    case StepMethod::VerticalAcceleration:
      return "vertical_acceleration";
    case StepMethod::Combined:
      return "combined";
  }
  return "?";
}

namespace {
// Ry(pitch) Rx(roll) from the sines and cosines of the angles (pitch in [-pi/2, pi/2], so
// cos_pitch >= 0): half angles by cos(a/2) = sqrt((1 + cos a) / 2), sin(a/2) = sin a / (2
// cos(a/2)), or from the sine's side when cos(a/2) is small (roll beyond +-90 degrees).
Eigen::Quaterniond tiltQuaternion(double sin_roll, double cos_roll, double sin_pitch,
                                  double cos_pitch) {
  double cr, sr;
  if (cos_roll >= 0.0) {
    cr = std::sqrt(0.5 * (1.0 + cos_roll));
    sr = sin_roll / (2.0 * cr);
  } else {
    sr = std::copysign(std::sqrt(0.5 * (1.0 - cos_roll)), sin_roll);
    cr = sin_roll / (2.0 * sr);
  }
  const double cp = std::sqrt(0.5 * (1.0 + cos_pitch));
  const double sp = sin_pitch / (2.0 * cp);
  return Eigen::Quaterniond(cp * cr, cp * sr, sp * cr, -sp * sr);
}

const PipelineConfig& validated(const PipelineConfig& c) {
  validate(c);
  return c;
}

// forward_axis_auto: the steps before the lock from the vertical acceleration.
StepDetectorConfig initialSteps(const PipelineConfig& c) {
  StepDetectorConfig s = c.steps;
  if (c.forward_axis_auto) s.method = StepMethod::VerticalAcceleration;
  return s;
}

// The forward axis at start: the configured one, or the placement's default (also under
// forward_axis_auto until the estimate is taken).
Eigen::Vector3d startForwardAxis(const PipelineConfig& c) {
  if (c.forward_axis.norm() > 0.0 && !c.forward_axis_auto) return c.forward_axis.normalized();
  return c.placement == Placement::Waist ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
}

ForwardAxisConfig estimatorConfig(const PipelineConfig& c) {
  ForwardAxisConfig f = c.forward_estimate;
  f.gravity = c.steps.gravity;
  return f;
}

// The identity model's correct() returns its input unchanged (y - 0, / 1, - 0 * u: exact for
// finite y): skipped per sample when no calibration is set.
bool isIdentity(const SensorErrorModel& m) {
  return m.scale == Eigen::Vector3d::Ones() && m.bias.isZero(0.0) && m.nonorthogonality.isZero(0.0);
}

// All components finite: x - x is 0 for a finite x and NaN for an infinite or NaN one, and a NaN
// carries through the sum (one comparison; Eigen's allFinite tests and branches per component).
bool allFinite3(const Eigen::Vector3d& v) { return (v - v).sum() == 0.0; }
}  // namespace

FusionPipeline::FusionPipeline(const PipelineConfig& config)
    : config_(validated(config)),
      attitude_(config.attitude),
      heading_(config.heading),
      hard_iron_(config.heading.mag_hard_iron_running, config.heading.mag_offset),
      moving_(config.moving),
      steps_(initialSteps(config)),
      forward_estimator_(estimatorConfig(config)) {
  tilt_variance_ = config_.tilt_sigma * config_.tilt_sigma;
  accel_identity_ = isIdentity(config_.accel_calibration);
  gyro_identity_ = isIdentity(config_.gyro_calibration);
  gyro_to_accel_frame_.setIdentity();
  const double angle = config_.gyro_frame_rotation.norm();
  gyro_frame_identity_ = !(angle > 0.0);
  if (angle > 0.0) {
    gyro_to_accel_frame_ = Eigen::AngleAxisd(angle, config_.gyro_frame_rotation / angle)
                               .toRotationMatrix()
                               .transpose();
  }
  forward_axis_ = startForwardAxis(config_);
  running_hard_iron_ = config_.heading.mag_hard_iron == MagHardIron::Running;
}

std::vector<StepEvent> FusionPipeline::finish() {
  std::vector<StepEvent> out;
  steps_.finish(out);
  labelField(out, 0);
  counters_.steps += out.size();
  return out;
}

void FusionPipeline::reset() {
  attitude_.reset();
  heading_.reset();
  have_mount_ = false;
  moving_.reset();
  steps_.reset();
  field_.reset();
  hard_iron_.reset();
  have_oriented_q_ = false;
  // The forward axis from the walk restarts too (time going back: another walk, or the same
  // bag again), and with forward_axis_auto the lock and the detector before it, as at start.
  forward_estimator_.reset();
  if (config_.forward_axis_auto) {
    steps_ = StepDetector(initialSteps(config_));
    forward_axis_ = startForwardAxis(config_);
    locked_ = false;
    lock_time_ = 0.0;
    switch_pending_ = false;
    index_offset_ = 0;
  }
  have_t_ = false;
  still_time_ = 0.0;
}

// Every sample: the common case (time moved on by at most max_gap) here, inline, the rest out of
// line.
inline bool FusionPipeline::advanceTime(double t, double& dt, std::vector<StepEvent>& bridged) {
  if (have_t_ && t - last_t_ > 0.0 && t - last_t_ <= config_.max_gap) {
    dt = t - last_t_;
    last_t_ = t;
    return true;
  }
  return advanceTimeIrregular(t, dt, bridged);
}

inline bool FusionPipeline::admitSample(bool finite, double t, double& dt,
                                        std::vector<StepEvent>& bridged) {
  if (!finite) {
    ++counters_.non_finite;
    return false;
  }
  if (!advanceTime(t, dt, bridged)) return false;
  ++counters_.samples;
  return true;
}

bool FusionPipeline::advanceTimeIrregular(double t, double& dt, std::vector<StepEvent>& bridged) {
  if (!have_t_) {
    have_t_ = true;
    last_t_ = t;
    dt = 0.0;
    return true;
  }
  dt = t - last_t_;
  if (dt < 0.0) {
    ++counters_.time_backwards;
    // Steps held at a bout start belong to the old time line: out with this sample.
    const std::size_t held = bridged.size();
    steps_.finish(bridged);
    labelField(bridged, held);
    counters_.steps += bridged.size() - held;
    reset();
    have_t_ = true;
    last_t_ = t;
    dt = 0.0;
    return true;
  }
  last_t_ = t;
  if (dt == 0.0) {
    ++counters_.zero_dt;
    steps_.resetIntegrators();
    return false;  // a duplicate stamp carries no new time: drop it
  }
  if (dt > config_.max_gap) {
    ++counters_.gaps;
    bridged = steps_.bridgeGap(t - dt, t);
    counters_.bridged_steps += bridged.size();
    counters_.steps += bridged.size();
    moving_.reset();
    still_time_ = 0.0;
    dt = 0.0;
  }
  return true;
}

std::optional<PipelineOutput> FusionPipeline::process(const ImuSample& s) {
  // Every return returns `result`, so it is constructed in the caller's slot (named return
  // value optimisation): the output, some 250 bytes, is built in place and never moved. A
  // skipped sample empties it.
  std::optional<PipelineOutput> result(std::in_place);
  PipelineOutput& out = *result;
  const bool has_gyro = s.gyro.has_value();
  const bool finite =
      std::isfinite(s.t) && allFinite3(s.accel) && (!has_gyro || allFinite3(*s.gyro));
  double dt;
  if (!admitSample(finite, s.t, dt, out.steps)) {
    result.reset();
    return result;
  }

  const Eigen::Vector3d accel =
      accel_identity_ ? s.accel : config_.accel_calibration.correct(s.accel);
  std::optional<Eigen::Vector3d> corrected;
  const std::optional<Eigen::Vector3d>& field = consumedField(s.mag, corrected);
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
  if (has_gyro) {
    gyro = gyro_identity_ ? *s.gyro : config_.gyro_calibration.correct(*s.gyro);
    if (!gyro_frame_identity_) gyro = gyro_to_accel_frame_ * gyro;
  }
  out.t = s.t;
  out.accel = accel;
  // The tilt filter's bias integral learns only while not walking (moving index of the previous
  // sample; see AttitudeFilter::update).
  out.initialised = attitude_.update(dt, accel, gyro, !(moving_.index() > 0.0), has_gyro);
  if (!out.initialised) return result;

  if (!have_mount_) {
    q_mount_ = attitude_.quaternion();
    mount_matrix_ = q_mount_.toRotationMatrix();
    Eigen::Vector3d f = q_mount_ * forward_axis_;
    f.z() = 0.0;
    // A forward axis that is vertical at start has no heading: fall back to the horizontal axis
    // closest to it (counted as a warning by the caller through forwardAxisDegenerate()).
    forward_degenerate_ = f.norm() < 0.1;
    if (forward_degenerate_) f = Eigen::Vector3d::UnitX();
    forward_level_ = f.normalized();
    bias_level_ = heading_.gyroBias();
    bias_body_ = q_mount_.conjugate() * bias_level_;
    have_mount_ = true;
  }
  // Both unit quaternions (the filter renormalises its own every sample): the product is unit
  // to rounding.
  const Eigen::Quaterniond q_level = attitude_.quaternion() * q_mount_.conjugate();
  // ZYX tilt of the level frame as sines and cosines (R = Rz Ry Rx: R20 = -sin(pitch),
  // R21 = cos(pitch) sin(roll), R22 = cos(pitch) cos(roll)), without inverse trigonometry.
  const double qw = q_level.w(), qx = q_level.x(), qy = q_level.y(), qz = q_level.z();
  const double r20 = 2.0 * (qx * qz - qw * qy);
  const double r21 = 2.0 * (qy * qz + qw * qx);
  const double r22 = 1.0 - 2.0 * (qx * qx + qy * qy);
  // cos(pitch) = |(R21, R22)| (also accurate near +-90 degrees, where 1 - sin^2 is not).
  const double sin_pitch = std::clamp(-r20, -1.0, 1.0);
  const double cos_pitch = std::sqrt(r21 * r21 + r22 * r22);
  const double inv_cp = cos_pitch > 0.0 ? 1.0 / cos_pitch : 0.0;
  const double sin_roll = cos_pitch > 0.0 ? r21 * inv_cp : 0.0;
  const double cos_roll = cos_pitch > 0.0 ? r22 * inv_cp : 1.0;
  const Eigen::Vector3d gyro_level = mount_matrix_ * gyro;
  double yaw = 0.0, yaw_var = 0.0;
  if (has_gyro) {
    // Stationary for bias learning: still for a while and no step recently.
    if (moving_.index() <= 0.0) {
      still_time_ += dt;
    } else {
      still_time_ = 0.0;
    }
    const bool stationary = still_time_ >= config_.heading.stationary_hold &&
                            s.t - steps_.lastStepTime() >= config_.heading.step_quiet_time;
    yaw = heading_.updateFromLevelRow(dt, gyro_level, r21, r22, cos_pitch, inv_cp, stationary);
    out.stationary = heading_.learning();
    if (s.mag) {
      if (s.mag->allFinite()) {
        if (field) {
          const double roll = std::atan2(r21, r22);
          const double pitch = std::asin(std::clamp(-r20, -1.0, 1.0));
          const double before = heading_.unwrappedYaw();
          if (heading_.updateMagnetometer(dt, q_mount_ * *field, roll, pitch)) {
            yaw = heading_.yaw();
            // The orientations' yaw frame moved with the heading: the fit's B with it.
            if (running_hard_iron_) hard_iron_.turnWorld(heading_.unwrappedYaw() - before);
          }
        }
      } else {
        ++counters_.non_finite_mag;
      }
    }
    yaw_var = heading_.yawVariance();
    out.unwrapped_yaw = heading_.unwrappedYaw();
  }
  if (heading_.gyroBias() != bias_level_) {  // changes only while learning
    bias_level_ = heading_.gyroBias();
    bias_body_ = q_mount_.conjugate() * bias_level_;
  }
  out.gyro = gyro - bias_body_;
  // The step detector reads accelerations along, across and up the walking direction, which do
  // not depend on the yaw: they are taken in the tilt frame (the level frame without its yaw:
  // T = Ry(pitch) Rx(roll) of the mounting frame), straight from the sines and cosines above,
  // so the steps do not wait for the heading, its sine and cosine and the output quaternion.
  // T v = (cp vx + sp (sr vy + cr vz), cr vy - sr vz, -sp vx + cp (sr vy + cr vz)).
  const auto tilt = [&](const Eigen::Vector3d& v) {
    const double u = sin_roll * v.y() + cos_roll * v.z();
    return Eigen::Vector3d(cos_pitch * v.x() + sin_pitch * u, cos_roll * v.y() - sin_roll * v.z(),
                           cos_pitch * u - sin_pitch * v.x());
  };
  const Eigen::Vector3d f_tilt = tilt(mount_matrix_ * accel);
  // World-z rate: the third row of T times the bias-free rate in the mounting frame.
  const Eigen::Vector3d rate_level = gyro_level - bias_level_;
  const double yaw_rate =
      has_gyro ? cos_pitch * (sin_roll * rate_level.y() + cos_roll * rate_level.z()) -
                     sin_pitch * rate_level.x()
               : 0.0;
  // The walking direction there: the horizontal part of T forward_level_ (forward_level_ is
  // horizontal), (cp fx + sp sr fy, cr fy); in the world, that turned by the yaw.
  const double hx = cos_pitch * forward_level_.x() + sin_pitch * sin_roll * forward_level_.y();
  const double hy = cos_roll * forward_level_.y();
  const double h_norm = std::sqrt(hx * hx + hy * hy);
  // The output orientation q = Rz(yaw) T q_mount (the heading replaces the level frame's own
  // yaw), T from the half angles; Rz(yaw) = (cos h, 0, 0, sin h), h = yaw / 2: 8 products.
  const Eigen::Quaterniond p_tilt =
      tiltQuaternion(sin_roll, cos_roll, sin_pitch, cos_pitch) * q_mount_;
  double ch, sh;
  sinCos(0.5 * yaw, sh, ch);  // yaw in [-pi, pi): the polynomial's range
  const Eigen::Quaterniond q(ch * p_tilt.w() - sh * p_tilt.z(), ch * p_tilt.x() - sh * p_tilt.y(),
                             ch * p_tilt.y() + sh * p_tilt.x(), ch * p_tilt.z() + sh * p_tilt.w());
  const double cy = (ch - sh) * (ch + sh), sy = 2.0 * sh * ch;  // cos(yaw), sin(yaw)
  Eigen::Vector3d forward_tilt;
  if (h_norm > 0.1) {
    const double inv = 1.0 / h_norm;
    forward_tilt = Eigen::Vector3d(hx * inv, hy * inv, 0.0);
    last_forward_ = Eigen::Vector3d(cy * forward_tilt.x() - sy * forward_tilt.y(),
                                    sy * forward_tilt.x() + cy * forward_tilt.y(), 0.0);
  } else {
    // The direction kept from before (forward axis near vertical), seen in the tilt frame.
    forward_tilt = Eigen::Vector3d(cy * last_forward_.x() + sy * last_forward_.y(),
                                   cy * last_forward_.y() - sy * last_forward_.x(), 0.0);
  }
  // This sample's field was corrected with the estimate from the samples before it; it joins
  // the estimate now (without a gyroscope the orientation has no yaw: nothing to fit).
  if (running_hard_iron_ && has_gyro && s.mag && s.mag->allFinite()) addToHardIron(s.t, q, *s.mag);
  stepStage(s.t, dt, accel, out.gyro, has_gyro, q, f_tilt, forward_tilt, yaw_rate, yaw_var,
            has_gyro, field, out);
  return result;
}

std::optional<PipelineOutput> FusionPipeline::processOriented(const OrientedSample& s) {
  std::optional<PipelineOutput> result(std::in_place);  // the only return value (see process())
  PipelineOutput& out = *result;
  const bool finite = std::isfinite(s.t) && s.accel.allFinite() && s.gyro.allFinite() &&
                      s.orientation.coeffs().allFinite() && s.orientation.norm() >= 1e-6;
  double dt;
  if (!admitSample(finite, s.t, dt, out.steps)) {
    result.reset();
    return result;
  }
  out.t = s.t;
  out.initialised = true;
  out.accel = s.accel;
  out.gyro = s.gyro;
  const Eigen::Quaterniond q = s.orientation.normalized();
  out.unwrapped_yaw = std::atan2(2.0 * (q.x() * q.y() + q.w() * q.z()),
                                 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
  Eigen::Vector3d fwd = q * forward_axis_;
  fwd.z() = 0.0;
  if (fwd.norm() > 0.1) last_forward_ = fwd.normalized();
  // World-z rate: the third row of R(q) times the body rate.
  const double yaw_rate = s.has_gyro
                              ? 2.0 * (q.x() * q.z() - q.w() * q.y()) * s.gyro.x() +
                                    2.0 * (q.y() * q.z() + q.w() * q.x()) * s.gyro.y() +
                                    (1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y())) * s.gyro.z()
                              : 0.0;
  std::optional<Eigen::Vector3d> corrected;
  const std::optional<Eigen::Vector3d>& field = consumedField(s.mag, corrected);
  if (running_hard_iron_) {
    // The heading source may move its yaw frame (a magnetic start heading after a while): a
    // turn about the world's z between this orientation and the last one carried on by the
    // gyro, beyond what integration and tilt corrections give in one sample, is taken as one.
    if (have_oriented_q_ && dt > 0.0 && s.has_gyro) {
      const double rate = s.gyro.norm();
      Eigen::Quaterniond predicted = oriented_q_;
      if (rate > 0.0) predicted = predicted * Eigen::AngleAxisd(rate * dt, s.gyro / rate);
      const Eigen::Quaterniond r = q * predicted.conjugate();
      const double turn = wrapAngle(2.0 * std::atan2(r.z(), r.w()));
      if (std::abs(turn) > kFrameTurn) hard_iron_.turnWorld(turn);
    }
    oriented_q_ = q;
    have_oriented_q_ = true;
    if (s.has_gyro && s.mag && s.mag->allFinite()) addToHardIron(s.t, q, *s.mag);
  }
  stepStage(s.t, dt, s.accel, s.gyro, s.has_gyro, q, q * s.accel, last_forward_, yaw_rate,
            s.yaw_variance, s.heading_valid, field, out);
  return result;
}

Eigen::Vector3d PipelineOutput::euler() const {
  // ZYX angles of the unit quaternion (eulerFromQuaternion without its normalisation).
  const double w = orientation.w(), x = orientation.x(), y = orientation.y(), z = orientation.z();
  return {std::atan2(2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)),
          std::asin(std::clamp(-2.0 * (x * z - w * y), -1.0, 1.0)),
          std::atan2(2.0 * (x * y + w * z), 1.0 - 2.0 * (y * y + z * z))};
}
double PipelineOutput::roll() const {
  const double w = orientation.w(), x = orientation.x(), y = orientation.y(), z = orientation.z();
  return std::atan2(2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y));
}
double PipelineOutput::pitch() const {
  const double w = orientation.w(), x = orientation.x(), y = orientation.y(), z = orientation.z();
  return std::asin(std::clamp(-2.0 * (x * z - w * y), -1.0, 1.0));
}
double PipelineOutput::yaw() const {
  const double w = orientation.w(), x = orientation.x(), y = orientation.y(), z = orientation.z();
  return std::atan2(2.0 * (x * y + w * z), 1.0 - 2.0 * (y * y + z * z));
}
double PipelineOutput::walkingHeading() const {
  return std::atan2(walking_direction.y(), walking_direction.x());
}

void FusionPipeline::stepStage(double t, double dt, const Eigen::Vector3d& accel,
                               const Eigen::Vector3d& gyro, bool has_gyro,
                               const Eigen::Quaterniond& q, const Eigen::Vector3d& f_frame,
                               const Eigen::Vector3d& forward_frame, double yaw_rate,
                               double yaw_var, bool heading_valid,
                               const std::optional<Eigen::Vector3d>& mag, PipelineOutput& out) {
  out.orientation = q;
  if (mag && mag->allFinite()) field_.add(t, q, *mag);
  out.heading_valid = heading_valid;
  // The output's covariance starts at zero: only its diagonal is set.
  out.orientation_covariance.diagonal() << tilt_variance_, tilt_variance_, yaw_var;

  out.moving_index = moving_.update(t, accel, gyro, has_gyro);
  // The vertical in body axes: the third row of R(q).
  const Eigen::Vector3d up(2.0 * (q.x() * q.z() - q.w() * q.y()),
                           2.0 * (q.y() * q.z() + q.w() * q.x()),
                           1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y()));
  forward_estimator_.update(dt, accel, up, yaw_rate, out.moving_index > 0.0);
  if (config_.forward_axis_auto && !locked_) {
    if (forward_estimator_.estimate().known) {
      lockForwardAxis(t);
    } else {
      heading_valid = false;  // the walking direction is not known yet
      out.heading_valid = false;
    }
  }
  // The detector is switched at rest (no step for max_step_interval, moving index <= 0), where a
  // bout starts as the detector expects it (its start rules), not in the middle of a walk.
  if (switch_pending_ && !(out.moving_index > 0.0) &&
      t - steps_.lastStepTime() > config_.steps.max_step_interval) {
    switchDetector(out.steps);
  }

  const Eigen::Vector3d a = f_frame - Eigen::Vector3d(0, 0, config_.steps.gravity);
  out.walking_direction = last_forward_.head<2>();

  StepInput in;
  in.t = t;
  in.dt = dt;
  in.forward_accel = a.dot(forward_frame);
  in.lateral_accel = a.y() * forward_frame.x() - a.x() * forward_frame.y();
  in.vertical_accel = a.z();
  in.specific_force_norm = moving_.lastAccelNorm();  // |accel|, computed there
  // The heading as its unit vector only (the detector takes (cos, sin) when given; the angle
  // itself is not computed here: NaN).
  in.heading = std::numeric_limits<double>::quiet_NaN();
  in.heading_cos = last_forward_.x();
  in.heading_sin = last_forward_.y();
  in.heading_variance = yaw_var;
  in.heading_valid = heading_valid;
  in.moving_index = out.moving_index;
  in.yaw_rate = yaw_rate;
  const std::size_t before = out.steps.size();
  steps_.update(in, out.steps);
  // After the switch of detectors the indices go on from the first one's.
  for (std::size_t i = before; i < out.steps.size(); ++i) out.steps[i].index += index_offset_;
  labelField(out.steps, before);
  counters_.steps += out.steps.size() - before;
  out.forward_velocity = steps_.signal();
}

void FusionPipeline::lockForwardAxis(double t) {
  locked_ = true;
  lock_time_ = t;
  forward_axis_ = forward_estimator_.estimate().axis;
  if (have_mount_) {
    Eigen::Vector3d f = q_mount_ * forward_axis_;
    f.z() = 0.0;
    forward_degenerate_ = f.norm() < 0.1;
    if (!forward_degenerate_) forward_level_ = f.normalized();
  }
  switch_pending_ = config_.steps.method != StepMethod::VerticalAcceleration;
}

void FusionPipeline::switchDetector(std::vector<StepEvent>& out) {
  const std::size_t before = out.size();
  steps_.finish(out);  // held steps (none at rest, normally)
  for (std::size_t i = before; i < out.size(); ++i) out[i].index += index_offset_;
  labelField(out, before);
  counters_.steps += out.size() - before;
  index_offset_ += steps_.count();
  steps_ = StepDetector(config_.steps);
  switch_pending_ = false;
}

std::optional<double> FusionPipeline::forwardAxisMismatch() const {
  const auto axis = forward_estimator_.axis();
  if (!axis) return std::nullopt;
  const double angle = horizontalAngle(forward_axis_, *axis, forward_estimator_.meanUp());
  if (!std::isfinite(angle)) return M_PI;  // the configured axis is vertical while walking
  return angle;
}

bool FusionPipeline::forwardAxisMismatched() const {
  const auto angle = forwardAxisMismatch();
  return angle && *angle > config_.forward_axis_tolerance;
}

std::string FusionPipeline::forwardAxisWarning() const {
  if (!forwardAxisMismatched()) return {};
  const Eigen::Vector3d& a = forward_axis_;
  const Eigen::Vector3d& e = forward_estimator_.estimate().axis;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "forward axis (%.3f, %.3f, %.3f) is %.0f deg from the axis the walk shows "
                "(%.3f, %.3f, %.3f)",
                a.x(), a.y(), a.z(), *forwardAxisMismatch() * 180.0 / M_PI, e.x(), e.y(), e.z());
  return buf;
}

std::string FusionPipeline::forwardAxisState() const {
  const ForwardAxisEstimate& e = forward_estimator_.estimate();
  char buf[256];
  if (e.known) {
    std::snprintf(buf, sizeof buf,
                  "(%.3f, %.3f, %.3f), standard error %.1f deg, sign score %.1f, %.0f s of "
                  "walking%s",
                  e.axis.x(), e.axis.y(), e.axis.z(), e.sigma * 180.0 / M_PI, e.sign_score,
                  e.walking_time, locked_ ? " (in use: forward_axis auto)" : "");
  } else {
    std::snprintf(buf, sizeof buf,
                  "not yet known (%llu windows, %.0f s of walking, standard error %.1f deg, sign "
                  "score %.1f)",
                  static_cast<unsigned long long>(e.windows), e.walking_time,
                  e.sigma * 180.0 / M_PI, e.sign_score);
  }
  return buf;
}

const std::optional<Eigen::Vector3d>& FusionPipeline::consumedField(
    const std::optional<Eigen::Vector3d>& raw, std::optional<Eigen::Vector3d>& corrected) const {
  if (!raw) return raw;
  if (!running_hard_iron_) {
    if (!config_.heading.mag_offset) return raw;
    corrected = *raw - *config_.heading.mag_offset;
  } else if (hard_iron_.known()) {
    corrected = *raw - hard_iron_.offset();
  } else if (config_.heading.mag_hard_iron_before == MagHardIronBefore::Uncorrected) {
    return raw;
  }
  return corrected;  // empty while waiting
}

void FusionPipeline::addToHardIron(double t, const Eigen::Quaterniond& q,
                                   const Eigen::Vector3d& mag) {
  if (!hard_iron_.add(t, q, mag) || !hard_iron_.known()) return;
  // The gates' reference from now on: the fitted world field's norm and dip.
  const Eigen::Vector3d& b = hard_iron_.worldField();
  heading_.setMagReference(b.norm(), std::atan2(-b.z(), std::hypot(b.x(), b.y())));
}

void FusionPipeline::labelField(std::vector<StepEvent>& steps, std::size_t from) const {
  for (std::size_t i = from; i < steps.size(); ++i) {
    steps[i].field_yaw = field_.yawBetween(steps[i].t - steps[i].period, steps[i].t);
  }
}

}  // namespace pdr_fusion
