// Plain data the parsers and readers produce: no ROS, SI units, time in seconds.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace pdr_driver {

// One inertial sample. accel [m/s^2, with gravity, sensor frame], gyro [rad/s], mag [T].
struct ImuSample {
  double t = 0.0;  // [s] device time when has_device_time, else 0 (the host stamps it)
  bool has_device_time = false;
  bool has_sequence = false;
  uint32_t sequence = 0;  // raw frame counter as sent (pdr protocol)
  bool has_stream_offset = false;
  uint64_t stream_offset =
      0;  // position of the sample's first frame in the byte stream (WitMotion)
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();
  bool has_gyro = false;
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
  bool has_mag = false;
  Eigen::Vector3d mag = Eigen::Vector3d::Zero();
  bool has_temperature = false;
  double temperature = 0.0;  // [degC]
};

// A magnetometer reading that arrives in a frame of its own (WitMotion 0x54). mag [T].
struct MagSample {
  double t = 0.0;
  bool has_device_time = false;
  Eigen::Vector3d mag = Eigen::Vector3d::Zero();
};

// A static pressure reading that arrives in a frame of its own (WitMotion 0x56, the p column of
// a csv stream); the host stamps it with the sample of its period, as it does the magnetometer's.
// In a ReadResult (a recording) t is the reading's own time, on the samples' clock.
struct PressureSample {
  double t = 0.0;         // [s] recordings only; 0 from a parser (the host stamps it)
  double pressure = 0.0;  // [Pa]
  double altitude = 0.0;  // [m] the module's own altitude estimate, as sent (not used here)
};

// A step the module detected on board (pdr protocol STEP_EVENT).
struct OnboardStep {
  double t = 0.0;  // [s] device time of the step's end
  bool has_device_time = true;
  uint32_t sequence = 0;
  uint32_t index = 0;    // step number since the module started
  double length = 0.0;   // [m]
  double heading = 0.0;  // [rad] ENU yaw, 0 = east, counter-clockwise
  double period = 0.0;   // [s]
};

// Identification the module sends (pdr protocol DEVICE_INFO).
struct DeviceInfo {
  uint8_t protocol_version = 0;
  double sample_rate = 0.0;  // [Hz]
  uint32_t serial_number = 0;
  std::string model;
  std::string firmware;
};

// Fused orientation some modules output (WitMotion 0x53 angles, BLE 0x61 angles). [rad]
struct Attitude {
  Eigen::Vector3d roll_pitch_yaw = Eigen::Vector3d::Zero();
};

using Message = std::variant<ImuSample, MagSample, PressureSample, OnboardStep, DeviceInfo>;

// Counters every parser keeps; the node reports them in diagnostics.
struct ParserCounters {
  uint64_t bytes = 0;            // bytes fed
  uint64_t frames = 0;           // frames that passed their checks
  uint64_t checksum_errors = 0;  // frames whose checksum/CRC failed (or malformed text lines)
  uint64_t resyncs = 0;          // times the parser had to skip bytes to find the next frame
  uint64_t bytes_skipped = 0;    // bytes discarded while hunting for a frame
  uint64_t sequence_gaps = 0;    // gap events in the frame counter
  uint64_t frames_lost = 0;      // frames missing according to the counter
  uint64_t unpaired = 0;         // WitMotion acceleration or rate frames dropped for lack of a pair
  uint64_t unknown_frames = 0;   // valid frames of a type this parser does not use
  uint64_t samples = 0;          // ImuSample messages emitted
};

}  // namespace pdr_driver
