// Reads the fusion configuration from the private parameters of a node, once, and validates it
// (validation in pdr_fusion/config_validation.cpp). Parameter names mirror the Config fields:
// ~attitude/crossover_hz, ~heading/use_magnetometer, ~moving/window, ~steps/method, ~placement,
// ~forward_axis ([x, y, z] or "auto"), ~forward_axis_tolerance, ~forward_estimate/*, ~max_gap,
// ~tilt_sigma, and the calibration as loaded from a
// calibration YAML into ~calibration: ~calibration/accel/{scale,bias,nonorthogonality} and
// ~calibration/gyro/{...} (lists of 3; absent = identity), or ~calibration_file: the YAML that
// pdr_calibrate writes (accelerometer: / gyroscope: sections, the gyro frame rotation when fitted;
// giving both forms is an error). Worded as every node's (pdr_driver/ros/params.h): a wrong type
// throws pdr_driver::ParamError "parameter /node/attitude/damping has the wrong type" (as do a
// bad list, calibration file or field of it); a value out of range throws ConfigError
// "parameter /node/attitude/damping = -1 is outside (0, 5]" (the core's validation).
#pragma once

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "pdr_fusion/fusion_pipeline.h"

namespace pdr_fusion {
namespace ros_layer {

// Where the calibration in use came from: the file's path, "parameters" or "none"; and the
// sections a calibration file lacked (those triads are used uncalibrated).
struct CalibrationSource {
  std::string source = "none";
  std::vector<std::string> missing_sections;
};

// Where heading.mag_offset came from ("parameter /node/heading/mag_offset", "store file F" or
// "none") and the store: ~heading/mag_offset_store (a phone's offset kept across sessions,
// calibration/mag_offset_store.h; empty: none; a file that is there is the offset, and then
// ~heading/mag_offset may not be given too) and ~heading/mag_offset_store_interval [s] (> 0).
struct MagOffsetSource {
  std::string from = "none";
  bool from_store = false;
  std::string store;
  double store_interval = 30.0;
};

PipelineConfig loadPipelineConfig(const ros::NodeHandle& pnh,
                                  CalibrationSource* calibration_source = nullptr,
                                  MagOffsetSource* mag_offset_source = nullptr);
SensorErrorModel loadSensorErrorModel(const ros::NodeHandle& pnh, const std::string& ns);

}  // namespace ros_layer
}  // namespace pdr_fusion
