#include "pdr_fusion/ros/param_loader.h"

#include <filesystem>
#include <vector>

#include "pdr_driver/ros/params.h"
#include "pdr_fusion/calibration/calibration_io.h"
#include "pdr_fusion/calibration/mag_offset_store.h"
#include "pdr_fusion/config_error.h"
#include "pdr_fusion/ros/building_overrides.h"

namespace pdr_fusion {
namespace ros_layer {
namespace {

using pdr_driver::ParamError;

// The documented default stays when the parameter is absent; a wrong type throws ParamError.
template <typename T>
void read(const ros::NodeHandle& pnh, const std::string& name, T& value) {
  value = pdr_driver::param(pnh, name, value);
}

// "parameter /node/<name>", as pdr_driver's helpers name it.
std::string named(const ros::NodeHandle& pnh, const std::string& name) {
  return "parameter " + pnh.resolveName(name);
}

void readVector(const ros::NodeHandle& pnh, const std::string& name, Eigen::Vector3d& v) {
  if (!pnh.hasParam(name)) return;
  const auto x = pdr_driver::param(pnh, name, std::vector<double>{});
  if (x.size() != 3) throw ParamError(named(pnh, name) + " must be a list of 3 numbers");
  v = Eigen::Vector3d(x[0], x[1], x[2]);
}

}  // namespace

SensorErrorModel loadSensorErrorModel(const ros::NodeHandle& pnh, const std::string& ns) {
  SensorErrorModel m;
  readVector(pnh, ns + "/scale", m.scale);
  readVector(pnh, ns + "/bias", m.bias);
  readVector(pnh, ns + "/nonorthogonality", m.nonorthogonality);
  if (!m.isValid()) {
    throw ParamError(named(pnh, ns) +
                     " is not a valid sensor error model (non-finite value or a zero scale "
                     "factor)");
  }
  return m;
}

namespace {

// ~calibration_file or ~calibration/{accel,gyro}/*, never both.
CalibrationSource loadCalibration(const ros::NodeHandle& pnh, PipelineConfig& c) {
  CalibrationSource src;
  const bool inline_params = pnh.hasParam("calibration");
  if (!pnh.hasParam("calibration_file")) {
    c.accel_calibration = loadSensorErrorModel(pnh, "calibration/accel");
    c.gyro_calibration = loadSensorErrorModel(pnh, "calibration/gyro");
    if (inline_params) src.source = "parameters";
    return src;
  }
  std::string path;
  read(pnh, "calibration_file", path);
  if (inline_params) {
    throw ParamError(named(pnh, "calibration_file") + " (" + path + ") and " +
                     pnh.resolveName("calibration") +
                     "/* are both set: give the calibration one way");
  }
  if (path.empty()) {
    throw ParamError(named(pnh, "calibration_file") + " is empty (omit it for no calibration)");
  }
  const auto loaded = calibration::loadCalibrationFile(path);
  if (!loaded) throw ParamError(named(pnh, "calibration_file") + ": " + loaded.error().message);
  src.source = path;
  src.missing_sections = calibration::applyCalibration(loaded.value(), c);
  return src;
}

// heading/mag_offset_store: the offset kept across sessions (mag_offset_store.h), the offset
// when its file is there; one not there yet is the store's first use.
MagOffsetSource readMagOffset(const ros::NodeHandle& pnh, HeadingConfig& h) {
  MagOffsetSource src;
  if (pnh.hasParam("heading/mag_offset")) {
    Eigen::Vector3d offset;
    readVector(pnh, "heading/mag_offset", offset);
    h.mag_offset = offset;
    src.from = named(pnh, "heading/mag_offset");
  }
  src.store_interval =
      pdr_driver::paramInRange(pnh, "heading/mag_offset_store_interval", src.store_interval, 0.0,
                               pdr_driver::kInf, pdr_driver::Interval::LowOpen);
  if (!pnh.hasParam("heading/mag_offset_store")) return src;
  const std::string store_name = named(pnh, "heading/mag_offset_store");
  read(pnh, "heading/mag_offset_store", src.store);
  if (src.store.empty()) throw ParamError(store_name + " is empty (omit it for no store)");
  std::optional<calibration::MagOffsetFile> stored;
  try {
    stored = calibration::readMagOffsetStore(src.store);
  } catch (const std::runtime_error& e) {
    throw ParamError(store_name + ": " + e.what());
  }
  if (!stored) {
    ROS_INFO("%s: %s is not there yet (the store's first use): starting %s", store_name.c_str(),
             src.store.c_str(),
             h.mag_offset ? "from heading/mag_offset" : "without a known offset");
    return src;
  }
  if (h.mag_offset) {
    throw ParamError(store_name + " (" + src.store + ", which holds an offset) and " +
                     pnh.resolveName("heading/mag_offset") +
                     " are both set: give the offset one way");
  }
  h.mag_offset = stored->offset;
  src.from = "store file " + src.store;
  src.from_store = true;
  return src;
}

// heading/mag_offset [T]: an offset known beforehand (a phone's, from an earlier walk), taken
// from every reading or, with running, the estimate's start. heading/mag_hard_iron: none (the
// field as read, less mag_offset) or running (the node's own running estimate,
// running_hard_iron.h). "walk" (each walk's own offset, fitted over the whole recording:
// pdr_offline --mag-hard-iron walk) needs the walk ahead, unless heading/mag_offset gives it; a
// building file fitted so says it, and its field constants suit no other reading of the field.
void readHardIron(const ros::NodeHandle& pnh, BuildingOverrides& building, HeadingConfig& h,
                  const MagOffsetSource& offset_source) {
  const std::string name = named(pnh, "heading/mag_hard_iron");
  std::string mode = toString(h.mag_hard_iron);
  read(pnh, "heading/mag_hard_iron", mode);
  building.apply("heading/mag_hard_iron", mode);
  const std::string offset_name = pnh.resolveName("heading/mag_offset");
  if (mode == "walk" && h.mag_offset) {
    mode = "none";  // the walk's offset, known beforehand: taken from every reading
  } else if (mode == "walk") {
    std::string what = name +
                       " = 'walk': each walk's own hard-iron offset is fitted over the whole "
                       "recording (pdr_offline --mag-hard-iron walk); a node cannot see the walk "
                       "ahead";
    if (building.active())
      what += " (building file " + building.path() + " says its walks were read so)";
    what += ": give the phone's offset, known beforehand, as " + offset_name + " [T]";
    if (building.active()) what += ", or fit the building without --mag-hard-iron walk";
    throw ParamError(what);
  } else if (mode == "none" && h.mag_offset && building.active()) {
    const std::string given = offset_source.from_store ? named(pnh, "heading/mag_offset_store") +
                                                             " (" + offset_source.store + ")"
                                                       : "parameter " + offset_name;
    throw ParamError(given + " conflicts with building file " + building.path() +
                     " (its mag_hard_iron: none: its field constants are of readings with no "
                     "offset taken)");
  }
  h.mag_hard_iron = magHardIronFromString(mode, name);
}

}  // namespace

PipelineConfig loadPipelineConfig(const ros::NodeHandle& pnh, CalibrationSource* source,
                                  MagOffsetSource* mag_offset_source) {
  // ~building_file's placement, step method and magnetic start heading replace the parameters
  // (an explicit one that says otherwise is refused there). A file fitted walk (its walks' field
  // read with their own offsets removed) and the running estimate started from an offset known
  // beforehand (heading/mag_offset, or a store that is there) read the field alike: accepted.
  std::vector<Reconciled> reconciled;
  std::string store;
  if (pnh.hasParam("heading/mag_offset") || (pnh.getParam("heading/mag_offset_store", store) &&
                                             !store.empty() && std::filesystem::exists(store)))
    reconciled.push_back({"heading/mag_hard_iron", "running", "walk"});
  BuildingOverrides building(pnh, building::Component::Fusion, reconciled);
  // The placement first: its defaults are what the other parameters override.
  std::string placement = toString(Placement::Waist);
  read(pnh, "placement", placement);
  building.apply("placement", placement);
  PipelineConfig c = pipelineDefaults(placementFromString(placement, named(pnh, "placement")));
  AttitudeConfig& a = c.attitude;
  read(pnh, "attitude/crossover_hz", a.crossover_hz);
  read(pnh, "attitude/damping", a.damping);
  read(pnh, "attitude/accel_tolerance", a.accel_tolerance);
  read(pnh, "attitude/gravity", a.gravity);
  read(pnh, "attitude/init_samples", a.init_samples);
  read(pnh, "attitude/init_accel_tolerance", a.init_accel_tolerance);
  read(pnh, "attitude/init_gyro_tolerance", a.init_gyro_tolerance);
  read(pnh, "attitude/init_timeout", a.init_timeout);
  read(pnh, "attitude/bias_confirm_time", a.bias_confirm_time);
  read(pnh, "attitude/innovation_tolerance", a.innovation_tolerance);
  read(pnh, "attitude/innovation_floor", a.innovation_floor);
  read(pnh, "attitude/reference_window", a.reference_window);
  read(pnh, "attitude/reference_turn_tolerance", a.reference_turn_tolerance);
  HeadingConfig& h = c.heading;
  read(pnh, "heading/initial_yaw", h.initial_yaw);
  read(pnh, "heading/gyro_noise_density", h.gyro_noise_density);
  read(pnh, "heading/bias_random_walk", h.bias_random_walk);
  read(pnh, "heading/initial_bias_sigma", h.initial_bias_sigma);
  read(pnh, "heading/bias_rate_threshold", h.bias_rate_threshold);
  read(pnh, "heading/bias_measurement_sigma", h.bias_measurement_sigma);
  read(pnh, "heading/stationary_hold", h.stationary_hold);
  read(pnh, "heading/step_quiet_time", h.step_quiet_time);
  read(pnh, "heading/bias_confirm_time", h.bias_confirm_time);
  read(pnh, "heading/use_magnetometer", h.use_magnetometer);
  building.apply("heading/use_magnetometer", h.use_magnetometer);
  read(pnh, "heading/mag_gain", h.mag_gain);
  building.apply("heading/mag_gain", h.mag_gain);
  read(pnh, "heading/mag_norm_tolerance", h.mag_norm_tolerance);
  read(pnh, "heading/mag_dip_tolerance", h.mag_dip_tolerance);
  read(pnh, "heading/mag_declination", h.mag_declination);
  read(pnh, "heading/mag_initial_yaw", h.mag_initial_yaw);
  building.apply("heading/mag_initial_yaw", h.mag_initial_yaw);
  const MagOffsetSource offset_source = readMagOffset(pnh, h);
  if (mag_offset_source) *mag_offset_source = offset_source;
  readHardIron(pnh, building, h, offset_source);
  std::string hard_iron_before = toString(h.mag_hard_iron_before);
  read(pnh, "heading/mag_hard_iron_before", hard_iron_before);
  h.mag_hard_iron_before =
      magHardIronBeforeFromString(hard_iron_before, named(pnh, "heading/mag_hard_iron_before"));
  read(pnh, "heading/mag_hard_iron_forgetting_time", h.mag_hard_iron_running.forgetting_time);
  read(pnh, "heading/mag_hard_iron_min_excitation", h.mag_hard_iron_running.min_excitation);
  read(pnh, "heading/mag_hard_iron_solve_interval", h.mag_hard_iron_running.solve_interval);
  read(pnh, "heading/mag_hard_iron_prior_time", h.mag_hard_iron_running.prior_time);
  MovingDetectorConfig& m = c.moving;
  read(pnh, "moving/window", m.window);
  read(pnh, "moving/accel_std_threshold", m.accel_std_threshold);
  read(pnh, "moving/gyro_std_threshold", m.gyro_std_threshold);
  StepDetectorConfig& s = c.steps;
  std::string method = toString(s.method);
  read(pnh, "steps/method", method);
  building.apply("steps/method", method);
  s.method = stepMethodFromString(method, named(pnh, "steps/method"));
  read(pnh, "steps/velocity_highpass_hz", s.velocity_highpass_hz);
  read(pnh, "steps/vertical_lowpass_hz", s.vertical_lowpass_hz);
  read(pnh, "steps/min_amplitude_velocity", s.min_amplitude_velocity);
  read(pnh, "steps/min_amplitude_vertical", s.min_amplitude_vertical);
  read(pnh, "steps/relative_amplitude", s.relative_amplitude);
  read(pnh, "steps/hysteresis_fraction", s.hysteresis_fraction);
  read(pnh, "steps/min_step_interval", s.min_step_interval);
  read(pnh, "steps/max_step_interval", s.max_step_interval);
  read(pnh, "steps/cadence_fraction", s.cadence_fraction);
  read(pnh, "steps/bridge_max_gap", s.bridge_max_gap);
  read(pnh, "steps/start_cadence_fraction", s.start_cadence_fraction);
  read(pnh, "steps/start_onset_fraction", s.start_onset_fraction);
  read(pnh, "steps/turn_fill_ratio", s.turn_fill_ratio);
  read(pnh, "steps/turn_fill_max_ratio", s.turn_fill_max_ratio);
  read(pnh, "steps/turn_steady_ratio", s.turn_steady_ratio);
  read(pnh, "steps/turn_min_rate", s.turn_min_rate);
  read(pnh, "steps/stop_slow_fraction", s.stop_slow_fraction);
  read(pnh, "steps/stop_trough_fraction", s.stop_trough_fraction);
  read(pnh, "steps/stop_sway_fraction", s.stop_sway_fraction);
  read(pnh, "steps/rest_activity_fraction", s.rest_activity_fraction);
  s.gravity = a.gravity;
  // forward_axis: [x, y, z], or "auto" (the estimate from the walk, PipelineConfig).
  std::string forward_text;
  if (pnh.getParam("forward_axis", forward_text)) {
    if (forward_text != "auto") {
      throw ParamError(named(pnh, "forward_axis") + " = '" + forward_text +
                       "' is neither a list of 3 numbers nor auto");
    }
    c.forward_axis_auto = true;
  } else {
    readVector(pnh, "forward_axis", c.forward_axis);
  }
  read(pnh, "forward_axis_tolerance", c.forward_axis_tolerance);
  ForwardAxisConfig& f = c.forward_estimate;
  read(pnh, "forward_estimate/highpass_hz", f.highpass_hz);
  read(pnh, "forward_estimate/window", f.window);
  read(pnh, "forward_estimate/min_windows", f.min_windows);
  read(pnh, "forward_estimate/max_sigma", f.max_sigma);
  read(pnh, "forward_estimate/min_sign_score", f.min_sign_score);
  read(pnh, "forward_estimate/turn_tolerance", f.turn_tolerance);
  read(pnh, "max_gap", c.max_gap);
  read(pnh, "tilt_sigma", c.tilt_sigma);
  building.checkAllApplied();
  const CalibrationSource calibration_source = loadCalibration(pnh, c);
  if (source) *source = calibration_source;
  validate(c, "parameter " + pnh.getNamespace() + "/", "/");
  return c;
}

}  // namespace ros_layer
}  // namespace pdr_fusion
