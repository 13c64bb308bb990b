// GetSensorData / IPIN competition logfiles (readIpinLog, recogniseIpinLog).
#include "pdr_driver/ipin_log.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "pdr_driver/csv_units.h"
#include "pdr_driver/printable_text.h"
#include "pdr_driver/text_table.h"
#include "recordings/triad_merge.h"

namespace pdr_driver {
using namespace text;

namespace {

// The tags of the app's header ("LogFile Data format"), version 2.1.
constexpr const char* kAppTags[] = {"ACCE", "GYRO", "MAGN", "PRES", "LIGH", "PROX", "HUMI",
                                    "TEMP", "AHRS", "GNSS", "WIFI", "BLUE", "BLE4", "SOUN",
                                    "RFID", "IMUX", "IMUL", "IMUI", "POSI"};

// WGS84: semi-major axis [m] and first eccentricity squared.
constexpr double kWgs84A = 6378137.0;
constexpr double kWgs84E2 = 6.69437999014e-3;

// The readings of one sensor tag, on its own clock until the end of the file.
struct SensorLines {
  std::vector<std::string> fields;  // the names after the tag, as the app's header names them
  std::vector<double> sensor_t;
  std::vector<Eigen::Vector3d> values;
  double lag = std::numeric_limits<double>::infinity();  // min AppTimestamp - SensorTimestamp
  std::size_t last_line = 0;
  std::size_t repeated = 0;
};

SensorLines withFields(std::vector<std::string> fields) {
  SensorLines s;
  s.fields = std::move(fields);
  return s;
}

std::vector<std::string> splitSemicolons(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ';');) fields.push_back(trim(f));
  if (!line.empty() && line.back() == ';') fields.emplace_back();  // "a;" has two fields
  return fields;
}

bool isAppTag(const std::string& tag) {
  for (const char* t : kAppTags)
    if (tag == t) return true;
  return false;
}

// Degrees of latitude / longitude to metres north / east at latitude `lat0` [deg]: the meridian
// and prime-vertical radii of curvature of the WGS84 ellipsoid.
Eigen::Vector2d metresPerRadian(double lat0) {
  const double s = std::sin(lat0 * M_PI / 180.0);
  const double w = 1.0 - kWgs84E2 * s * s;
  const double meridian = kWgs84A * (1.0 - kWgs84E2) / (w * std::sqrt(w));
  const double prime_vertical = kWgs84A / std::sqrt(w);
  return {prime_vertical * std::cos(lat0 * M_PI / 180.0), meridian};
}

std::string listed(const std::set<long>& values) {
  std::string out;
  for (long v : values) out += (out.empty() ? "" : ", ") + std::to_string(v);
  return out;
}

}  // namespace

ReadResult readIpinLog(const std::string& path, std::vector<Waypoint>* waypoints) {
  ReadResult r;
  std::ifstream in(path);
  r.error = openError(path, in);
  if (!r.error.empty()) return r;
  std::map<std::string, SensorLines> sensors = {
      {"ACCE", withFields({"AppTimestamp", "SensorTimestamp", "Acc_X", "Acc_Y", "Acc_Z"})},
      {"GYRO", withFields({"AppTimestamp", "SensorTimestamp", "Gyr_X", "Gyr_Y", "Gyr_Z"})},
      {"MAGN", withFields({"AppTimestamp", "SensorTimestamp", "Mag_X", "Mag_Y", "Mag_Z"})},
      {"PRES", withFields({"AppTimestamp", "SensorTimestamp", "Pres"})},
  };
  const std::vector<std::string> posi_fields = {"Timestamp", "Counter", "Latitude",
                                                "Longitude", "FloorID", "BuildingID"};
  std::map<std::string, std::size_t> other_tags;
  std::set<long> floors, buildings;
  std::size_t positions = 0;
  Eigen::Vector2d origin(0.0, 0.0), scale(0.0, 0.0);  // first POSI [deg]; metres per radian
  std::string line;
  const auto fail = [&](const std::string& message) {
    r.error = where(path, r.lines) + message + (in.eof() ? kCutShortNote : "");
    r.samples.clear();
    return std::move(r);
  };
  while (std::getline(in, line)) {
    if (++r.lines == 1) line = withoutBom(line);
    const std::string t = trim(line);
    if (t.empty()) {
      ++r.blank_lines;
      continue;
    }
    if (t[0] == '%') continue;  // the app's header
    const std::vector<std::string> f = splitSemicolons(t);
    if (f.size() < 2)
      return fail("expected TAG;fields separated by ';', got '" + printable(t, kQuotedBytes) + "'");
    const std::string& tag = f[0];
    const auto sensor = sensors.find(tag);
    if (sensor == sensors.end() && tag != "POSI") {
      ++other_tags[tag];
      continue;
    }
    const std::vector<std::string>& names =
        sensor != sensors.end() ? sensor->second.fields : posi_fields;
    std::vector<double> v(names.size());
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (k + 1 >= f.size())
        return fail(tag + ": no field " + std::to_string(k + 2) + " (" + names[k] +
                    "): " + std::to_string(f.size()) + " fields, expected " +
                    std::to_string(names.size() + 1) + " or more");
      if (!toDouble(f[k + 1], v[k]))
        return fail(tag + " field " + std::to_string(k + 2) + " (" + names[k] + "): '" +
                    printable(f[k + 1], kQuotedBytes) + "' is not a finite number");
    }
    if (tag == "POSI") {
      for (std::size_t k : {1, 4, 5}) {  // Counter, FloorID, BuildingID: whole numbers
        if (v[k] != std::floor(v[k]))
          return fail("POSI field " + std::to_string(k + 2) + " (" + names[k] + "): '" +
                      printable(f[k + 1], kQuotedBytes) + "' is not a whole number");
      }
      const double lat = v[2], lon = v[3];
      if (std::abs(lat) > 90.0 || std::abs(lon) > 180.0)
        return fail("POSI: latitude " + f[3] + ", longitude " + f[4] +
                    " are not degrees (|latitude| <= 90, |longitude| <= 180)");
      if (waypoints != nullptr && lat == 0.0 && lon == 0.0) {
        r.setting = ReadResult::Setting::kWaypoints;
        return fail(
            "POSI at latitude 0, longitude 0: the app's placeholder when a position is marked "
            "(its coordinates were never filled in), not a surveyed position");
      }
      floors.insert(static_cast<long>(v[4]));
      buildings.insert(static_cast<long>(v[5]));
      if (positions++ == 0) {
        origin = {lat, lon};
        scale = metresPerRadian(lat);
      }
      if (waypoints != nullptr) {
        const double east = (lon - origin.y()) * M_PI / 180.0 * scale.x();
        const double north = (lat - origin.x()) * M_PI / 180.0 * scale.y();
        waypoints->push_back({v[0], east, north});
      }
      continue;
    }
    SensorLines& s = sensor->second;
    const double app = v[0], sensor_t = v[1];
    if (!s.sensor_t.empty() && sensor_t <= s.sensor_t.back()) {
      if (sensor_t < s.sensor_t.back())
        return fail(tag + " field 3 (SensorTimestamp): " + f[2] +
                    " s is earlier than the one before it (line " + std::to_string(s.last_line) +
                    ")");
      ++s.repeated;  // at the same millisecond (the app writes %.3f): the first is kept
      continue;
    }
    Eigen::Vector3d value(v[2], 0.0, 0.0);
    if (tag == "PRES") {
      const std::string why =
          implausiblePressure(v[2], CsvImportOptions::PressureUnit::kMillibar, "");
      if (!why.empty()) return fail("PRES field 4 (Pres): " + why);
    } else {
      value = {v[2], v[3], v[4]};
    }
    s.sensor_t.push_back(sensor_t);
    s.values.push_back(value);
    s.lag = std::min(s.lag, app - sensor_t);
    s.last_line = r.lines;
  }
  // Each sensor's readings onto the app's clock.
  ReadResult gyro, mag;
  std::string offsets;  // each sensor's, for the notes
  for (auto& [tag, s] : sensors) {
    if (s.sensor_t.empty()) continue;
    for (std::size_t k = 0; k < s.sensor_t.size(); ++k) {
      const double t = s.sensor_t[k] + s.lag;
      if (tag == "PRES") {
        PressureSample p;
        p.t = t;
        p.pressure = s.values[k].x() * toPascal(CsvImportOptions::PressureUnit::kMillibar);
        r.pressures.push_back(p);
        continue;
      }
      ImuSample x;
      x.t = t;
      x.has_device_time = true;
      if (tag == "ACCE") {
        x.accel = s.values[k];
        r.samples.push_back(x);
      } else if (tag == "GYRO") {
        x.gyro = s.values[k];
        gyro.samples.push_back(x);
      } else {
        x.mag = s.values[k] * 1e-6;  // uT -> T
        mag.samples.push_back(x);
      }
    }
    char offset[96];
    std::snprintf(offset, sizeof offset, "%s %+.3f s (%zu readings)", tag.c_str(), s.lag,
                  s.sensor_t.size());
    offsets += std::string(offsets.empty() ? "" : ", ") + offset;
    if (s.repeated > 0)
      r.notes.push_back(tag + ": " + std::to_string(s.repeated) +
                        " readings at the same SensorTimestamp as the one before them left out");
  }
  r.notes.insert(r.notes.begin(),
                 "stamps = SensorTimestamp + each sensor's smallest AppTimestamp - "
                 "SensorTimestamp (its clock onto the app's): " +
                     offsets);
  if (r.samples.empty()) {
    r.error = path + ": no ACCE lines (a GetSensorData logfile's accelerometer)";
    return r;
  }
  if (!r.pressures.empty())
    r.notes.push_back(std::to_string(r.pressures.size()) + " pressure readings (PRES, mbar)");
  if (positions > 0)
    r.notes.push_back("POSI: " + std::to_string(positions) + " positions" +
                      (waypoints != nullptr
                           ? " as waypoints, east/north [m] of the first (latitude " +
                                 std::to_string(origin.x()) + ", longitude " +
                                 std::to_string(origin.y()) + ")"
                           : std::string(" (not read)")) +
                      "; floors " + listed(floors) + ", buildings " + listed(buildings) +
                      " (a waypoint carries no floor)");
  for (const auto& [tag, count] : other_tags)
    r.notes.push_back(printable(tag, kQuotedBytes) + ": " + std::to_string(count) +
                      " lines not imported" +
                      (isAppTag(tag) ? "" : " (not a tag of the app's header)"));
  if (!gyro.samples.empty()) {
    mergeTriad(r, gyro, path + " (GYRO)", &ImuSample::gyro, &ImuSample::has_gyro, true);
    r.has_gyro = true;
    if (r.samples.empty()) {
      r.error = path + ": no ACCE reading inside the span of the GYRO readings";
      return r;
    }
  } else {
    r.notes.push_back("no GYRO lines: accelerometer-only recording");
  }
  if (!mag.samples.empty()) {
    mergeTriad(r, mag, path + " (MAGN)", &ImuSample::mag, &ImuSample::has_mag, false);
    r.has_mag = true;
  }
  r.ok = true;
  return r;
}

bool recogniseIpinLog(const std::string& path, std::string* why) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  std::ifstream in(path);
  std::string line;
  for (std::size_t n = 1; std::getline(in, line) && n <= 1000; ++n) {
    if (n == 1) line = withoutBom(line);
    const std::string t = trim(line);
    if (t.empty() || t[0] == '%') continue;
    const bool tagged = t.size() > 5 && t[4] == ';' && isAppTag(t.substr(0, 4));
    if (tagged && why != nullptr)
      *why = "recognised as a GetSensorData logfile (--format " + std::string(kIpinLogFormat) +
             "): " + path + ":" + std::to_string(n) + " starts with '" + t.substr(0, 5) + "'";
    return tagged;
  }
  return false;
}

}  // namespace pdr_driver
