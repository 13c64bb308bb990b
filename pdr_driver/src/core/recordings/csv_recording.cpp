// CSV recordings with a header row (readImuCsv) and the CSV options of the command-line tools.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "pdr_driver/csv_units.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_driver/witmotion.h"
#include "recordings/text_table.h"
#include "recordings/triad_merge.h"

namespace pdr_driver {
using namespace text;

namespace {

// The columns of readImuCsv.

template <typename Unit>
bool chooseUnit(const std::map<std::string, Unit>& table, const std::string& name, Unit& unit,
                std::string* allowed) {
  const auto it = table.find(name);
  if (it != table.end()) {
    unit = it->second;
    return true;
  }
  allowed->clear();
  for (const auto& kv : table) *allowed += (allowed->empty() ? "" : ", ") + kv.first;
  return false;
}
using O = CsvImportOptions;
}  // namespace

bool parseTimeUnit(const std::string& name, O::TimeUnit& unit, std::string* allowed) {
  static const std::map<std::string, O::TimeUnit> t = {{"s", O::TimeUnit::kSeconds},
                                                       {"ms", O::TimeUnit::kMilliseconds},
                                                       {"us", O::TimeUnit::kMicroseconds},
                                                       {"ns", O::TimeUnit::kNanoseconds}};
  return chooseUnit(t, name, unit, allowed);
}

bool parseAccelUnit(const std::string& name, O::AccelUnit& unit, std::string* allowed) {
  static const std::map<std::string, O::AccelUnit> t = {{"mps2", O::AccelUnit::kMps2},
                                                        {"g", O::AccelUnit::kG}};
  return chooseUnit(t, name, unit, allowed);
}

bool parseGyroUnit(const std::string& name, O::GyroUnit& unit, std::string* allowed) {
  static const std::map<std::string, O::GyroUnit> t = {{"rads", O::GyroUnit::kRadPerSec},
                                                       {"degs", O::GyroUnit::kDegPerSec}};
  return chooseUnit(t, name, unit, allowed);
}

bool parseMagUnit(const std::string& name, O::MagUnit& unit, std::string* allowed) {
  static const std::map<std::string, O::MagUnit> t = {
      {"uT", O::MagUnit::kMicroTesla}, {"T", O::MagUnit::kTesla}, {"gauss", O::MagUnit::kGauss}};
  return chooseUnit(t, name, unit, allowed);
}

// Time units per second; t is divided by it (a correctly rounded division gives the same double
// as the decimal seconds would: 1574559495401 ms -> 1574559495.401 s).
double unitsPerSecond(O::TimeUnit unit) {
  switch (unit) {
    case O::TimeUnit::kMilliseconds:
      return 1e3;
    case O::TimeUnit::kMicroseconds:
      return 1e6;
    case O::TimeUnit::kNanoseconds:
      return 1e9;
    case O::TimeUnit::kSeconds:
      break;
  }
  return 1.0;
}

double toMetresPerSecond2(O::AccelUnit unit) {
  return unit == O::AccelUnit::kG ? kStandardGravity : 1.0;
}

double toRadiansPerSecond(O::GyroUnit unit) {
  return unit == O::GyroUnit::kDegPerSec ? M_PI / 180.0 : 1.0;
}

double toTesla(O::MagUnit unit) {
  return unit == O::MagUnit::kMicroTesla ? 1e-6 : unit == O::MagUnit::kGauss ? 1e-4 : 1.0;
}

const char* const kCsvOptionsHelp =
    "    --time-unit s|ms|us|ns     unit of the t column (default s)\n"
    "    --accel-unit mps2|g        (default mps2)\n"
    "    --gyro-unit rads|degs      (default rads)\n"
    "    --mag-unit uT|T|gauss      (default uT)\n"
    "    --column NAME=HEADER       read column NAME (t, ax ay az, gx gy gz, mx my mz) from the\n"
    "                               file's column HEADER, e.g. --column 'ax=Acceleration x\n"
    "                               (m/s^2)'; repeat for each (case does not matter)\n"
    "    --gyro-file F, --mag-file F  the gyro / magnetometer in files of their own (t and\n"
    "                               gx gy gz / mx my mz), interpolated onto the accelerometer's\n"
    "                               stamps (one file per sensor, as phone apps export)\n";

bool isCsvOption(const std::string& flag) {
  return flag == "--time-unit" || flag == "--accel-unit" || flag == "--gyro-unit" ||
         flag == "--mag-unit" || flag == "--column" || flag == "--gyro-file" ||
         flag == "--mag-file";
}

bool applyCsvOption(const std::string& flag, const std::string& value, CsvImportOptions& options,
                    std::string* error) {
  std::string allowed;
  auto check = [&](bool known) {
    if (!known) *error = flag + " '" + value + "' unknown (" + allowed + ")";
    return true;
  };
  error->clear();
  if (flag == "--time-unit") return check(parseTimeUnit(value, options.time, &allowed));
  if (flag == "--accel-unit") return check(parseAccelUnit(value, options.accel, &allowed));
  if (flag == "--gyro-unit") return check(parseGyroUnit(value, options.gyro, &allowed));
  if (flag == "--mag-unit") return check(parseMagUnit(value, options.mag, &allowed));
  if (flag == "--gyro-file" || flag == "--mag-file") {
    std::string& file = flag == "--gyro-file" ? options.gyro_file : options.mag_file;
    if (value.empty())
      *error = flag + " needs a file name";
    else if (!file.empty())
      *error = flag + " is given twice";
    else
      file = value;
    return true;
  }
  if (flag != "--column") return false;  // isCsvOption's list, kept in step with this one
  const auto eq = value.find('=');
  const std::string name = eq == std::string::npos ? value : lower(trim(value.substr(0, eq)));
  const std::string header = eq == std::string::npos ? "" : trim(value.substr(eq + 1));
  if (eq == std::string::npos || header.empty())
    *error = "--column '" + value + "': expected NAME=HEADER (e.g. ax=Acceleration x (m/s^2))";
  else if (std::find(std::begin(kCsvFieldNames), std::end(kCsvFieldNames), name) ==
           std::end(kCsvFieldNames))
    *error = "--column '" + value + "': '" + name +
             "' is not a column name (t, ax ay az, gx gy gz, mx my mz)";
  else if (options.columns.count(name))
    *error = "--column '" + value + "': " + name + " is given twice";
  else
    options.columns[name] = header;
  return true;
}

namespace {

// One CSV table with the columns `own` (of kCsvFieldNames; the file's names through o.columns), of
// which t and the first triad are required, the other triads read where the file has them.
ReadResult readCsvTable(const std::string& path, const CsvImportOptions& o,
                        const std::vector<std::string>& own) {
  ReadResult r;
  std::ifstream in(path);
  r.error = openError(path, in);
  if (!r.error.empty()) return r;
  std::string line;
  // Header: the first non-empty line.
  while (std::getline(in, line)) {
    ++r.lines;
    if (r.lines == 1) line = withoutBom(line);
    if (!trim(line).empty()) break;
    ++r.blank_lines;
  }
  if (trim(line).empty()) {
    r.error = path + ": empty file (a header row t,ax,ay,az[,gx,gy,gz][,mx,my,mz] is needed)";
    return r;
  }
  const bool comma = line.find(',') != std::string::npos;
  const std::vector<std::string> header = split(trim(line), comma);
  std::map<std::string, std::size_t> in_file;  // lower-case header name -> index
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string name = lower(header[i]);
    if (in_file.count(name)) {
      r.error = where(path, r.lines) + "column '" + header[i] + "' appears twice";
      return r;
    }
    in_file[name] = i;
  }
  // Our column name -> index, through the caller's header names where given (a mapped name
  // must be there).
  std::map<std::string, std::size_t> col;
  for (const std::string& name : own) {
    const auto mapped = o.columns.find(name);
    const std::string wanted = mapped == o.columns.end() ? name : lower(mapped->second);
    const auto it = in_file.find(wanted);
    if (it != in_file.end()) {
      col[name] = it->second;
    } else if (mapped != o.columns.end()) {
      r.error = where(path, r.lines) + "header has no column '" + mapped->second + "' (given for " +
                name + ")";
      return r;
    }
  }
  // own = t, then triads: "t, ax ay az" needed, "gx gy gz, mx my mz" optional.
  auto triad = [&](std::size_t k) { return own[k] + " " + own[k + 1] + " " + own[k + 2]; };
  const std::string needs = own[0] + ", " + triad(1);
  std::string optional;
  for (std::size_t k = 4; k + 2 < own.size(); k += 3)
    optional += (optional.empty() ? "" : ", ") + triad(k);
  for (std::size_t k = 0; k < 4; ++k) {
    if (!col.count(own[k])) {
      r.error = where(path, r.lines) + "header has no column '" + own[k] + "' (needs " + needs +
                (optional.empty() ? "" : "; optional " + optional) +
                "; other header names are given as NAME=HEADER)";
      return r;
    }
  }
  bool has_accel = false;
  auto group = [&](const char* a, const char* b, const char* c, bool& present) {
    const int n = static_cast<int>(col.count(a) + col.count(b) + col.count(c));
    present = n == 3;
    if (n != 0 && n != 3) {
      r.error = where(path, r.lines) + "columns " + a + " " + b + " " + c +
                " must all be present or all absent";
      return false;
    }
    return true;
  };
  if (!group("ax", "ay", "az", has_accel) || !group("gx", "gy", "gz", r.has_gyro) ||
      !group("mx", "my", "mz", r.has_mag))
    return r;
  for (std::size_t i = 0; i < header.size(); ++i) {
    const bool used =
        std::any_of(col.begin(), col.end(), [&](const auto& c) { return c.second == i; });
    if (!used) r.notes.push_back("column '" + header[i] + "' ignored");
  }
  const double kt = unitsPerSecond(o.time);
  const double ka = toMetresPerSecond2(o.accel);
  const double kg = toRadiansPerSecond(o.gyro);
  const double km = toTesla(o.mag);
  DataRows rows(in, path, header, col, comma, r);
  while (rows.next()) {
    ImuSample s;
    s.has_device_time = true;
    if (!rows.get("t", s.t)) return r;
    s.t /= kt;
    if (!r.samples.empty() && s.t <= r.samples.back().t) {
      rows.fail("t = " + rows.field("t") + " does not increase (previous sample at " +
                std::to_string(r.samples.back().t) + ")");
      return r;
    }
    if (has_accel) {
      if (!rows.getVector("ax", "ay", "az", s.accel)) return r;
      s.accel *= ka;
    }
    if (r.has_gyro) {
      if (!rows.getVector("gx", "gy", "gz", s.gyro)) return r;
      s.has_gyro = true;
      s.gyro *= kg;
    }
    if (r.has_mag) {
      if (!rows.getVector("mx", "my", "mz", s.mag)) return r;
      s.has_mag = true;
      s.mag *= km;
    }
    r.samples.push_back(s);
  }
  if (!r.error.empty()) return r;
  if (r.samples.empty()) {
    r.error = path + ": no samples after the header";
    return r;
  }
  r.ok = true;
  return r;
}

}  // namespace

ReadResult readImuCsv(const std::string& path, const CsvImportOptions& o) {
  std::vector<std::string> own = {"t", "ax", "ay", "az"};
  if (o.gyro_file.empty()) own.insert(own.end(), {"gx", "gy", "gz"});
  if (o.mag_file.empty()) own.insert(own.end(), {"mx", "my", "mz"});
  ReadResult r = readCsvTable(path, o, own);
  if (!r.ok) return r;
  auto merge = [&](const std::string& file, const std::vector<std::string>& columns, bool& has,
                   Eigen::Vector3d ImuSample::*field, bool ImuSample::*present, bool drop) {
    if (file.empty()) return true;
    const ReadResult other = readCsvTable(file, o, columns);
    if (!other.ok) {
      r.ok = false;
      r.error = other.error;
      return false;
    }
    for (const std::string& note : other.notes) r.notes.push_back(file + ": " + note);
    mergeTriad(r, other, file, field, present, drop);
    has = true;
    return true;
  };
  if (!merge(o.gyro_file, {"t", "gx", "gy", "gz"}, r.has_gyro, &ImuSample::gyro,
             &ImuSample::has_gyro, true) ||
      !merge(o.mag_file, {"t", "mx", "my", "mz"}, r.has_mag, &ImuSample::mag, &ImuSample::has_mag,
             false))
    return r;
  if (r.samples.empty()) {
    r.ok = false;
    r.error = path + ": no sample inside the time span of " + o.gyro_file;
    return r;
  }
  if (!r.has_gyro) r.notes.push_back("no gyro columns: accelerometer-only recording");
  return r;
}

}  // namespace pdr_driver
