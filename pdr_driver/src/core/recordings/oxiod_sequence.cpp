// OxIOD sequences (readOxiodImu, readOxiodVicon): the dataset's headerless CSVs read by position
// with readImuCsv / DataRows; CoreMotion's gravity and user acceleration [g, inertial force]
// turned into the specific force [m/s^2].
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

#include "pdr_driver/oxiod.h"
#include "pdr_driver/text_table.h"

namespace pdr_driver {
using namespace text;
namespace fs = std::filesystem;

namespace {

// The columns of imuN.csv, by position, under the names the dataset's description gives them.
const std::vector<std::string>& imuColumns() {
  static const std::vector<std::string> names = {"Time",
                                                 "attitude_roll(radians)",
                                                 "attitude_pitch(radians)",
                                                 "attitude_yaw(radians)",
                                                 "rotation_rate_x(radians/s)",
                                                 "rotation_rate_y(radians/s)",
                                                 "rotation_rate_z(radians/s)",
                                                 "gravity_x(G)",
                                                 "gravity_y(G)",
                                                 "gravity_z(G)",
                                                 "user_acc_x(G)",
                                                 "user_acc_y(G)",
                                                 "user_acc_z(G)",
                                                 "magnetic_field_x(microteslas)",
                                                 "magnetic_field_y(microteslas)",
                                                 "magnetic_field_z(microteslas)"};
  return names;
}

// The columns of viN.csv, by position.
const std::vector<std::string>& viconColumns() {
  static const std::vector<std::string> names = {"Time",          "Header",        "translation.x",
                                                 "translation.y", "translation.z", "rotation.x",
                                                 "rotation.y",    "rotation.z",    "rotation.w"};
  return names;
}

// imuN.csv read with `accel` (the three column names) as its accelerometer, the rotation rate
// and the magnetic field.
ReadResult readWithAccel(const std::string& path, const char* x, const char* y, const char* z) {
  CsvImportOptions o;
  o.column_names = imuColumns();
  o.row_rate = kOxiodRate;  // Time is written to 5 digits, one value for a whole file
  o.accel = CsvImportOptions::AccelUnit::kMps2;  // [g] kept as read, scaled below
  o.gyro = CsvImportOptions::GyroUnit::kRadPerSec;
  o.mag = CsvImportOptions::MagUnit::kMicroTesla;
  o.columns = {{"ax", x},
               {"ay", y},
               {"az", z},
               {"gx", "rotation_rate_x(radians/s)"},
               {"gy", "rotation_rate_y(radians/s)"},
               {"gz", "rotation_rate_z(radians/s)"},
               {"mx", "magnetic_field_x(microteslas)"},
               {"my", "magnetic_field_y(microteslas)"},
               {"mz", "magnetic_field_z(microteslas)"}};
  return readImuCsv(path, o);
}

}  // namespace

ReadResult readOxiodImu(const std::string& path) {
  if (fs::path(path).parent_path().filename() == "raw") {
    ReadResult refused;
    refused.error = path +
                    ": a raw/ file: only the syn/ files' layout is known (pdr_driver README, "
                    "\"OxIOD\"); pass the syn/ file of the same name";
    return refused;
  }
  ReadResult r = readWithAccel(path, "user_acc_x(G)", "user_acc_y(G)", "user_acc_z(G)");
  if (!r.ok) return r;
  const ReadResult g = readWithAccel(path, "gravity_x(G)", "gravity_y(G)", "gravity_z(G)");
  if (!g.ok) {
    r.ok = false;
    r.error = g.error;
    return r;
  }
  if (g.samples.size() != r.samples.size()) {  // one file read twice: cannot differ
    r.ok = false;
    r.error = path + ": read twice with different row counts";
    return r;
  }
  for (std::size_t i = 0; i < r.samples.size(); ++i)
    r.samples[i].accel = -(r.samples[i].accel + g.samples[i].accel) * kCoreMotionG;
  // The first pass left the gravity columns out as unread; the second read them.
  r.notes.erase(
      std::remove_if(r.notes.begin(), r.notes.end(),
                     [](const std::string& n) { return n.rfind("column 'gravity_", 0) == 0; }),
      r.notes.end());
  r.rate = kOxiodRate;
  r.notes.push_back(path + ": OxIOD imu file (no header, 16 columns by position): accel = -(" +
                    "gravity + user_acc) * 9.81 m/s^2 (CoreMotion's inertial force in g turned to "
                    "the specific force, Android/ROS convention); rotation_rate [rad/s]; "
                    "magnetic_field [uT] axes as written; attitude not read; stamps = row / 100 "
                    "Hz (the Time column, 5 significant digits, cannot order the rows)");
  return r;
}

std::string oxiodViconPath(const std::string& imu_path) {
  const fs::path p(imu_path);
  static const std::regex name("imu([0-9]+)\\.csv");
  std::smatch m;
  const std::string file = p.filename().string();
  if (!std::regex_match(file, m, name)) return "";
  return (p.parent_path() / ("vi" + m[1].str() + ".csv")).string();
}

bool readOxiodVicon(const std::string& vi_path, const std::string& imu_path, const ReadResult& imu,
                    double spacing, std::vector<Waypoint>& waypoints, std::string* error) {
  std::ifstream in(vi_path);
  *error = openError(vi_path, in);
  if (!error->empty()) return false;
  TextTable rows(in, vi_path, TableFormat());
  rows.setHeader(viconColumns());
  std::size_t n = 0;
  waypoints.clear();
  while (rows.next()) {
    double x = 0.0, y = 0.0;
    if (!rows.number("translation.x", x) || !rows.number("translation.y", y)) break;
    if (n >= imu.samples.size()) {
      rows.fail("more rows than " + imu_path + " has samples (" +
                std::to_string(imu.samples.size()) +
                "): the syn files are synchronised row by row");
      break;
    }
    const double t = imu.samples[n++].t;
    if (waypoints.empty() || t >= waypoints.back().t + spacing) waypoints.push_back({t, x, y});
  }
  *error = rows.error();
  if (error->empty() && n != imu.samples.size())
    *error = vi_path + ": " + std::to_string(n) + " rows, " + imu_path + " has " +
             std::to_string(imu.samples.size()) +
             " samples: the syn files are synchronised row by row (is this a raw/ file?)";
  return error->empty();
}

}  // namespace pdr_driver
