// Configuration of the imu_driver node, read once and validated in one place (ROS-free so the
// rules are unit-tested). Units: SI unless the name says otherwise.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pdr_driver/csv_stream_parser.h"
#include "pdr_driver/stream_parser.h"
#include "pdr_driver/transport.h"
#include "pdr_driver/witmotion.h"
#include "pdr_driver/witmotion_commands.h"

namespace pdr_driver {

struct DriverConfig {
  std::string port;                    // URL or device path (required)
  std::string protocol = "witmotion";  // witmotion | pdr | csv
  std::string frame_id = "imu_link";
  std::string witmotion_variant = "auto";  // auto | standard | ble
  double accel_range_g = 16.0;             // WitMotion accelerometer full scale [g]: 2, 4, 8, 16
  double gyro_range_dps = 2000.0;   // WitMotion gyro full scale [deg/s]: 250, 500, 1000, 2000
  double angle_range_deg = 180.0;   // WitMotion angle full scale [deg]: (0, 360]
  double mag_tesla_per_lsb = 1e-7;  // WitMotion magnetometer scale [T/LSB]: (0, 1e-3]
  double linear_acceleration_stddev = 0.05;  // [m/s^2] >= 0, published covariance = stddev^2
  double angular_velocity_stddev = 0.005;    // [rad/s] >= 0
  double magnetic_field_stddev = 1e-6;       // [T] >= 0
  // [Pa] [0, 1000]: imu/pressure's variance = stddev^2; 0 = unknown (FluidPressure's convention;
  // WitMotion states no barometer noise)
  double fluid_pressure_stddev = 0.0;
  double timeout = 1.0;            // [s] silence before reconnecting: (0, 60]
  double expected_rate = 100.0;    // [Hz] sample rate of the module: (0, 2000]
  bool expected_rate_set = false;  // ~expected_rate was given (else it follows witmotion_rate)
  // witmotion protocol: the output rate [Hz] written to the module after every (re)connect
  // (witmotion_commands.h's rates); 0 = leave the module as it is. Not over udp:// (receive-only).
  double witmotion_rate = 0.0;
  bool witmotion_save = false;       // also save the settings to the module's flash
  double rate_tolerance = 0.1;       // [-] relative deviation before a diagnostics warning: (0, 1]
  double reconnect_min_delay = 0.1;  // [s] first back-off: [0.01, 10]
  double reconnect_max_delay = 2.0;  // [s] back-off cap: [reconnect_min_delay, 60]
  double diagnostic_period = 1.0;    // [s] (0, 60]
  // csv protocol: the fields of a line and their units (the names of `pdr import`'s options).
  std::string csv_columns = "t,ax,ay,az,gx,gy,gz,mx,my,mz";  // see parseCsvColumns
  std::string csv_delimiter = ",";                           // , ; tab
  std::string csv_time_unit = "s";                           // s ms us ns
  std::string csv_accel_unit = "mps2";                       // mps2 g
  std::string csv_gyro_unit = "rads";                        // rads degs
  std::string csv_mag_unit = "uT";                           // uT T gauss
  std::string csv_pressure_unit = "hPa";                     // Pa hPa kPa mbar (of a p column)
  PortSpec port_spec;                                        // filled by validate()
  CsvLayout csv_layout;                                      // filled by validate()
  std::vector<WitmotionCommand> witmotion_commands;          // filled by validate()
};

// The numeric fields' ranges, one table for the node (which reads them with
// pdr_driver/ros/params.h's paramInRange) and validateConfig: [lo, hi], or (lo, hi] when lo_open;
// with lo_field set the lower end is that field's value (reconnect_max_delay from
// reconnect_min_delay, which comes first).
struct DriverRange {
  const char* name;  // the parameter, without "~"
  double DriverConfig::*field;
  double lo, hi;
  bool lo_open;
  double DriverConfig::*lo_field;
};
const std::vector<DriverRange>& driverRanges();

// Checks every field; false with the reason: "parameter ~name = value is outside (lo, hi]" for a
// range (params.h's wording), "parameter ~name = value: reason (allowed: ...)" for the others.
// With a ~witmotion_rate it fills witmotion_commands and, unless expected_rate_set, sets
// expected_rate to that rate.
bool validateConfig(DriverConfig& config, std::string& error);

// The parser for config.protocol (validated).
std::unique_ptr<StreamParser> makeParser(const DriverConfig& config);

// Exponential reconnect back-off: min, 2 min, 4 min, ... capped at max.
class ReconnectBackoff {
 public:
  ReconnectBackoff(double min_delay, double max_delay) : min_(min_delay), max_(max_delay) {}
  double next();  // the delay before the next attempt [s]
  void reset() { current_ = 0.0; }

 private:
  double min_, max_;
  double current_ = 0.0;
};

}  // namespace pdr_driver
