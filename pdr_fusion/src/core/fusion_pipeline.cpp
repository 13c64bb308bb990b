#include "pdr_fusion/fusion_pipeline.h"

#include <Eigen/Geometry>
#include <cmath>
#include <utility>

#include "pdr_fusion/config_error.h"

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
const PipelineConfig& validated(const PipelineConfig& c) {
  validate(c);
  return c;
}
}  // namespace

FusionPipeline::FusionPipeline(const PipelineConfig& config)
    : config_(validated(config)),
      attitude_(config.attitude),
      heading_(config.heading),
      moving_(config.moving),
      steps_(config.steps) {
  gyro_to_accel_frame_.setIdentity();
  const double angle = config_.gyro_frame_rotation.norm();
  if (angle > 0.0) {
    gyro_to_accel_frame_ =
        Eigen::AngleAxisd(angle, config_.gyro_frame_rotation / angle).toRotationMatrix().transpose();
  }
  if (config_.forward_axis.norm() > 0.0) {
    forward_axis_ = config_.forward_axis.normalized();
  } else {
    forward_axis_ =
        config_.placement == Placement::Waist ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  }
}

void FusionPipeline::reset() {
  attitude_.reset();
  heading_.reset();
  have_mount_ = false;
  moving_.reset();
  steps_.reset();
  have_t_ = false;
  still_time_ = 0.0;
}

std::optional<double> FusionPipeline::advanceTime(double t, std::vector<StepEvent>& bridged) {
  if (!have_t_) {
    have_t_ = true;
    last_t_ = t;
    return 0.0;
  }
  const double dt = t - last_t_;
  if (dt < 0.0) {
    ++counters_.time_backwards;
    reset();
    have_t_ = true;
    last_t_ = t;
    return 0.0;
  }
  last_t_ = t;
  if (dt == 0.0) {
    ++counters_.zero_dt;
    steps_.resetIntegrators();
    return std::nullopt;  // a duplicate stamp carries no new time: drop it
  }
  if (dt > config_.max_gap) {
    ++counters_.gaps;
    bridged = steps_.bridgeGap(t - dt, t);
    counters_.bridged_steps += bridged.size();
    counters_.steps += bridged.size();
    moving_.reset();
    still_time_ = 0.0;
    return 0.0;
  }
  return dt;
}

std::optional<PipelineOutput> FusionPipeline::process(const ImuSample& s) {
  const bool has_gyro = s.gyro.has_value();
  if (!std::isfinite(s.t) || !s.accel.allFinite() || (has_gyro && !s.gyro->allFinite())) {
    ++counters_.non_finite;
    return std::nullopt;
  }
  std::vector<StepEvent> bridged;
  const auto dt_opt = advanceTime(s.t, bridged);
  if (!dt_opt) return std::nullopt;
  const double dt = *dt_opt;
  ++counters_.samples;

  const Eigen::Vector3d accel = config_.accel_calibration.correct(s.accel);
  const Eigen::Vector3d gyro =
      has_gyro ? (gyro_to_accel_frame_ * config_.gyro_calibration.correct(*s.gyro)).eval()
               : Eigen::Vector3d::Zero().eval();
  PipelineOutput out;
  out.t = s.t;
  out.steps = std::move(bridged);
  out.accel = accel;
  out.initialised = attitude_.update(dt, accel, gyro);
  if (!out.initialised) return out;

  if (!have_mount_) {
    q_mount_ = attitude_.quaternion();
    Eigen::Vector3d f = q_mount_ * forward_axis_;
    f.z() = 0.0;
    // A forward axis that is vertical at start has no heading: fall back to the horizontal axis
    // closest to it (counted as a warning by the caller through forwardAxisDegenerate()).
    forward_degenerate_ = f.norm() < 0.1;
    if (forward_degenerate_) f = Eigen::Vector3d::UnitX();
    forward_level_ = f.normalized();
    have_mount_ = true;
  }
  const Eigen::Quaterniond q_level = attitude_.quaternion() * q_mount_.conjugate();
  const Eigen::Vector3d tilt = eulerFromQuaternion(q_level);
  const double roll = tilt.x();
  const double pitch = tilt.y();
  const Eigen::Vector3d gyro_level = q_mount_ * gyro;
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
    heading_.update(dt, gyro_level, roll, pitch, stationary);
    out.stationary = heading_.learning();
    if (s.mag) {
      if (s.mag->allFinite()) {
        heading_.updateMagnetometer(dt, q_mount_ * *s.mag, roll, pitch);
      } else {
        ++counters_.non_finite_mag;
      }
    }
    yaw = heading_.yaw();
    yaw_var = heading_.yawVariance();
    out.unwrapped_yaw = heading_.unwrappedYaw();
  }
  out.gyro = gyro - q_mount_.conjugate() * heading_.gyroBias();
  const Eigen::Quaterniond q_level_yawed = quaternionFromEuler(roll, pitch, yaw);
  const Eigen::Quaterniond q = q_level_yawed * q_mount_;
  Eigen::Vector3d fwd = q_level_yawed * forward_level_;
  fwd.z() = 0.0;
  if (fwd.norm() > 0.1) last_forward_ = fwd.normalized();
  stepStage(s.t, dt, accel, out.gyro, has_gyro, q, yaw_var, has_gyro, true, out);
  return out;
}

std::optional<PipelineOutput> FusionPipeline::processOriented(const OrientedSample& s) {
  if (!std::isfinite(s.t) || !s.accel.allFinite() || !s.gyro.allFinite() ||
      !s.orientation.coeffs().allFinite() || s.orientation.norm() < 1e-6) {
    ++counters_.non_finite;
    return std::nullopt;
  }
  std::vector<StepEvent> bridged;
  const auto dt_opt = advanceTime(s.t, bridged);
  if (!dt_opt) return std::nullopt;
  ++counters_.samples;
  PipelineOutput out;
  out.t = s.t;
  out.steps = std::move(bridged);
  out.initialised = true;
  out.accel = s.accel;
  out.gyro = s.gyro;
  const Eigen::Quaterniond q = s.orientation.normalized();
  const Eigen::Vector3d e = eulerFromQuaternion(q);
  out.unwrapped_yaw = e.z();
  stepStage(s.t, *dt_opt, s.accel, s.gyro, s.has_gyro, q, s.yaw_variance, s.heading_valid, false,
            out);
  return out;
}

void FusionPipeline::stepStage(double t, double dt, const Eigen::Vector3d& accel,
                               const Eigen::Vector3d& gyro, bool has_gyro,
                               const Eigen::Quaterniond& q, double yaw_var, bool heading_valid,
                               bool level_forward, PipelineOutput& out) {
  const Eigen::Vector3d e = eulerFromQuaternion(q);
  out.orientation = q;
  out.roll = e.x();
  out.pitch = e.y();
  out.yaw = e.z();
  out.heading_valid = heading_valid;
  const double tilt_var = config_.tilt_sigma * config_.tilt_sigma;
  out.orientation_covariance = Eigen::Vector3d(tilt_var, tilt_var, yaw_var).asDiagonal();

  out.moving_index = moving_.update(t, accel, gyro, has_gyro);

  const Eigen::Vector3d a_world = q * accel - Eigen::Vector3d(0, 0, config_.steps.gravity);
  if (!level_forward) {
    Eigen::Vector3d fwd = q * forward_axis_;
    fwd.z() = 0.0;
    if (fwd.norm() > 0.1) last_forward_ = fwd.normalized();
  }
  out.walking_heading = std::atan2(last_forward_.y(), last_forward_.x());

  StepInput in;
  in.t = t;
  in.dt = dt;
  in.forward_accel = a_world.dot(last_forward_);
  in.vertical_accel = a_world.z();
  in.specific_force_norm = accel.norm();
  in.heading = out.walking_heading;
  in.heading_variance = yaw_var;
  in.heading_valid = heading_valid;
  in.moving_index = out.moving_index;
  if (auto step = steps_.update(in)) {
    out.steps.push_back(*step);
    ++counters_.steps;
  }
  out.forward_velocity = steps_.signal();
}

}  // namespace pdr_fusion
