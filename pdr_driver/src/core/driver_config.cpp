#include "pdr_driver/driver_config.h"

#include <algorithm>
#include <cmath>

#include "pdr_driver/csv_stream_parser.h"
#include "pdr_driver/csv_units.h"
#include "pdr_driver/decimal_number.h"
#include "pdr_driver/pdr_parser.h"

namespace pdr_driver {
namespace {

bool inRange(const DriverRange& r, const DriverConfig& c, std::string& error) {
  const double v = c.*r.field;
  const double lo = r.lo_field ? c.*r.lo_field : r.lo;
  const bool ok = std::isfinite(v) && (r.lo_open ? v > lo : v >= lo) && v <= r.hi;
  if (!ok) {
    error = std::string("parameter ~") + r.name + " = " + formatNumber(v) + " is outside " +
            (r.lo_open ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(r.hi) + "]";
  }
  return ok;
}

bool oneOf(const char* name, double v, std::initializer_list<double> allowed, std::string& error,
           const char* unit) {
  for (double a : allowed)
    if (v == a) return true;
  std::string list;
  for (double a : allowed) list += (list.empty() ? "" : ", ") + formatNumber(a);
  error = std::string("parameter ~") + name + " = " + formatNumber(v) +
          ": not a range the modules offer " + "(allowed: " + list + " " + unit + ")";
  return false;
}

// The ~csv_* parameters into c.csv_layout.
bool validateCsv(DriverConfig& c, std::string& error) {
  std::string why;
  CsvLayout layout;
  if (!parseCsvColumns(c.csv_columns, layout, why)) {
    error = "parameter ~csv_columns = '" + c.csv_columns + "': " + why;
    return false;
  }
  if (c.csv_delimiter == "," || c.csv_delimiter == ";") {
    layout.delimiter = c.csv_delimiter[0];
  } else if (c.csv_delimiter == "tab") {
    layout.delimiter = '\t';
  } else {
    error = "parameter ~csv_delimiter = '" + c.csv_delimiter + "': unknown (allowed: , ; tab)";
    return false;
  }
  auto unit = [&](const char* name, const std::string& value, bool known) {
    if (!known)
      error =
          std::string("parameter ~") + name + " = '" + value + "': unknown (allowed: " + why + ")";
    return known;
  };
  CsvImportOptions u;
  if (!unit("csv_time_unit", c.csv_time_unit, parseTimeUnit(c.csv_time_unit, u.time, &why)) ||
      !unit("csv_accel_unit", c.csv_accel_unit, parseAccelUnit(c.csv_accel_unit, u.accel, &why)) ||
      !unit("csv_gyro_unit", c.csv_gyro_unit, parseGyroUnit(c.csv_gyro_unit, u.gyro, &why)) ||
      !unit("csv_mag_unit", c.csv_mag_unit, parseMagUnit(c.csv_mag_unit, u.mag, &why)) ||
      !unit("csv_pressure_unit", c.csv_pressure_unit,
            parsePressureUnit(c.csv_pressure_unit, u.pressure, &why)))
    return false;
  layout.time_units_per_second = unitsPerSecond(u.time);
  layout.accel_scale = toMetresPerSecond2(u.accel);
  layout.gyro_scale = toRadiansPerSecond(u.gyro);
  layout.mag_scale = toTesla(u.mag);
  layout.pressure_unit = u.pressure;
  c.csv_layout = layout;
  return true;
}

// ~witmotion_rate / ~witmotion_save into c.witmotion_commands (and the expected rate).
bool validateWitmotionRate(DriverConfig& c, std::string& error) {
  c.witmotion_commands.clear();
  if (c.witmotion_rate == 0.0 && !c.witmotion_save) return true;
  const std::string where = "parameter ~witmotion_rate = " + formatNumber(c.witmotion_rate) + ": ";
  if (c.witmotion_rate == 0.0) {
    error = "parameter ~witmotion_save = true: needs a ~witmotion_rate to save (allowed: " +
            witmotionRateList() + " Hz)";
    return false;
  }
  if (c.protocol != "witmotion") {
    error = where + "configures WitMotion modules only, not the " + c.protocol +
            " protocol (leave it at 0)";
    return false;
  }
  if (c.port_spec.kind == PortSpec::Kind::kUdp) {
    error = where + "the port " + c.port +
            " only receives, nothing can be written to the module over UDP (set the rate over "
            "a serial, Bluetooth or TCP link, or with WitMotion's app, and leave this at 0)";
    return false;
  }
  if (!witmotionRateCommands(c.witmotion_rate, c.witmotion_save, "~witmotion_rate",
                             c.witmotion_commands, error))
    return false;
  if (!c.expected_rate_set) c.expected_rate = c.witmotion_rate;
  return true;
}

}  // namespace

const std::vector<DriverRange>& driverRanges() {
  using C = DriverConfig;
  static const std::vector<DriverRange> ranges = {
      {"angle_range_deg", &C::angle_range_deg, 0, 360, true, nullptr},               // deg
      {"mag_tesla_per_lsb", &C::mag_tesla_per_lsb, 0, 1e-3, true, nullptr},          // T/LSB
      {"linear_acceleration_stddev", &C::linear_acceleration_stddev, 0, 100, false,  // m/s^2
       nullptr},
      {"angular_velocity_stddev", &C::angular_velocity_stddev, 0, 10, false, nullptr},  // rad/s
      {"magnetic_field_stddev", &C::magnetic_field_stddev, 0, 1e-3, false, nullptr},    // T
      {"fluid_pressure_stddev", &C::fluid_pressure_stddev, 0, 1000, false, nullptr},    // Pa
      {"timeout", &C::timeout, 0, 60, true, nullptr},                                   // s
      {"expected_rate", &C::expected_rate, 0, 2000, true, nullptr},                     // Hz
      {"rate_tolerance", &C::rate_tolerance, 0, 1, true, nullptr},
      {"reconnect_min_delay", &C::reconnect_min_delay, 0.01, 10, false, nullptr},  // s
      {"reconnect_max_delay", &C::reconnect_max_delay, 0, 60, false,               // s
       &C::reconnect_min_delay},
      {"diagnostic_period", &C::diagnostic_period, 0, 60, true, nullptr},  // s
  };
  return ranges;
}

bool validateConfig(DriverConfig& c, std::string& error) {
  if (c.port.empty()) {
    error =
        "parameter ~port is not set (e.g. /dev/rfcomm0, rfcomm://AA:BB:CC:DD:EE:FF/1, "
        "tcp://192.168.4.1:8899, udp://:5555)";
    return false;
  }
  std::string why;
  if (!parsePortUrl(c.port, c.port_spec, why)) {
    error = "parameter ~port = '" + c.port + "': " + why;
    return false;
  }
  if (c.protocol != "witmotion" && c.protocol != "pdr" && c.protocol != "csv") {
    error = "parameter ~protocol = '" + c.protocol + "': unknown (allowed: witmotion, pdr, csv)";
    return false;
  }
  if (c.witmotion_variant != "auto" && c.witmotion_variant != "standard" &&
      c.witmotion_variant != "ble") {
    error = "parameter ~witmotion_variant = '" + c.witmotion_variant +
            "': unknown (allowed: auto, standard, ble)";
    return false;
  }
  if (!validateCsv(c, error) || !validateWitmotionRate(c, error)) return false;
  // A text protocol over UDP: the end of a datagram ends its last line.
  c.port_spec.datagram_line_end = c.protocol == "csv";
  if (c.frame_id.empty()) {
    error = "parameter ~frame_id is empty (allowed: a non-empty tf frame name)";
    return false;
  }
  return oneOf("accel_range_g", c.accel_range_g, {2, 4, 8, 16}, error, "g") &&
         oneOf("gyro_range_dps", c.gyro_range_dps, {250, 500, 1000, 2000}, error, "deg/s") &&
         std::all_of(driverRanges().begin(), driverRanges().end(),
                     [&](const DriverRange& r) { return inRange(r, c, error); });
}

std::unique_ptr<StreamParser> makeParser(const DriverConfig& c) {
  if (c.protocol == "pdr") return std::make_unique<PdrParser>();
  if (c.protocol == "csv") return std::make_unique<CsvStreamParser>(c.csv_layout);
  WitmotionRanges r;
  r.accel_g = c.accel_range_g;
  r.gyro_dps = c.gyro_range_dps;
  r.angle_deg = c.angle_range_deg;
  r.mag_tesla_per_lsb = c.mag_tesla_per_lsb;
  const WitmotionVariant v = c.witmotion_variant == "standard" ? WitmotionVariant::kStandard
                             : c.witmotion_variant == "ble"    ? WitmotionVariant::kBle
                                                               : WitmotionVariant::kAuto;
  return std::make_unique<WitmotionParser>(r, v);
}

double ReconnectBackoff::next() {
  current_ = current_ <= 0.0 ? min_ : std::min(max_, current_ * 2.0);
  return current_;
}

}  // namespace pdr_driver
