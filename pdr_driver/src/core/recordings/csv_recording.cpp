// CSV recordings with a header row (readImuCsv) and the CSV options of the command-line tools.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>

#include "pdr_driver/csv_units.h"
#include "pdr_driver/printable_text.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_driver/text_table.h"
#include "recordings/triad_merge.h"

namespace pdr_driver {
using namespace text;

const char* const kCsvOptionsHelp =
    "    --time-unit s|ms|us|ns     unit of the t column (default s)\n"
    "    --accel-unit mps2|g        (default mps2)\n"
    "    --gyro-unit rads|degs      (default rads)\n"
    "    --mag-unit uT|T|gauss      (default uT)\n"
    "    --pressure-unit Pa|hPa|kPa|mbar  of the p column (default hPa, as Android and phone\n"
    "                               apps give it); a reading outside 300-1100 hPa is an error\n"
    "    --column NAME=HEADER       read column NAME (t, ax ay az, gx gy gz, mx my mz, p) from\n"
    "                               the file's column HEADER, e.g. --column 'ax=Acceleration x\n"
    "                               (m/s^2)'; repeat for each (case does not matter)\n"
    "    --gyro-file F, --mag-file F  the gyro / magnetometer in files of their own (t and\n"
    "                               gx gy gz / mx my mz), interpolated onto the accelerometer's\n"
    "                               stamps (one file per sensor, as phone apps export)\n"
    "    --pressure-file F          the barometer in a file of its own (t and p), kept at its\n"
    "                               own stamps (not interpolated)\n";

bool isCsvOption(const std::string& flag) {
  return flag == "--time-unit" || flag == "--accel-unit" || flag == "--gyro-unit" ||
         flag == "--mag-unit" || flag == "--pressure-unit" || flag == "--column" ||
         flag == "--gyro-file" || flag == "--mag-file" || flag == "--pressure-file";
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
  if (flag == "--pressure-unit") return check(parsePressureUnit(value, options.pressure, &allowed));
  if (flag == "--gyro-file" || flag == "--mag-file" || flag == "--pressure-file") {
    std::string& file = flag == "--gyro-file"  ? options.gyro_file
                        : flag == "--mag-file" ? options.mag_file
                                               : options.pressure_file;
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
             "' is not a column name (t, ax ay az, gx gy gz, mx my mz, p)";
  else if (options.columns.count(name))
    *error = "--column '" + value + "': " + name + " is given twice";
  else
    options.columns[name] = header;
  return true;
}

namespace {

// The table's rows all read: the lines counted into r, false with r.error set when a row failed.
bool rowsRead(const TextTable& rows, ReadResult& r) {
  r.lines = rows.lines();
  r.blank_lines = rows.blankLines();
  r.error = rows.error();
  return r.error.empty();
}

// Opens `path` into `in` and reads its header (the first non-empty line), finding the columns
// `own` (of kCsvFieldNames) under the file's names given in o.columns (a mapped name must be
// there) or their own: the table, its columns under our names (setKeys). Null with r.error set;
// `layout` names the header wanted in an empty file's error.
std::unique_ptr<TextTable> openTable(const std::string& path, const CsvImportOptions& o,
                                     const std::vector<std::string>& own, const char* layout,
                                     std::ifstream& in, ReadResult& r) {
  in.open(path);
  r.error = openError(path, in);
  if (!r.error.empty()) return nullptr;
  auto t = std::make_unique<TextTable>(in, path, TableFormat());
  TextTable& table = *t;
  if (!o.column_names.empty())  // no header row: the columns by position
    table.setHeader(o.column_names);
  else
    table.readHeader(path + ": empty file (a header row " + layout + " is needed)");
  if (!rowsRead(table, r)) return nullptr;
  std::map<std::string, std::size_t> col;  // our column name -> index
  for (const std::string& name : own) {
    const auto mapped = o.columns.find(name);
    const std::string wanted = mapped == o.columns.end() ? name : mapped->second;
    const std::size_t i = table.find(wanted);
    if (i != std::string::npos) {
      col[name] = i;
    } else if (mapped != o.columns.end()) {
      table.require({wanted}, "given for " + name);
      r.error = table.error();
      return nullptr;
    }
  }
  table.setKeys(col);
  for (std::size_t i = 0; i < table.header().size(); ++i) {
    const bool used =
        std::any_of(col.begin(), col.end(), [&](const auto& c) { return c.second == i; });
    if (!used)
      r.notes.push_back("column '" + printable(table.header()[i], kQuotedBytes) + "' ignored");
  }
  return t;
}

// Reads the row's t into `t` (seconds), which must come after `previous` (when there is one),
// or equal it when `equal_allowed` (a repeated row, which the caller checks).
bool readTime(TextTable& rows, double kt, const double* previous, double& t,
              bool equal_allowed = false) {
  if (!rows.number("t", t)) return false;
  t /= kt;
  if (previous != nullptr && (t < *previous || (t == *previous && !equal_allowed)))
    return rows.fail("t = " + rows.cell("t") + " does not increase (previous row at " +
                     std::to_string(*previous) + ")");
  return true;
}

// A row at the previous row's t (o.drop_repeated_rows): true when it repeats that row's values
// (to be left out and counted), false with r.error set when its values differ.
bool repeatsPrevious(TextTable& rows, bool same, double t) {
  if (same) return true;
  rows.fail("t = " + rows.cell("t") + " repeats the previous row's time (" + std::to_string(t) +
            ") with other values");
  return false;
}

std::string repeatedNote(std::size_t n) {
  return std::to_string(n) + " rows repeating the previous row (same t and values) left out";
}

// The row's p as a barometer reading at t: false (r.error set; r.setting kPressureUnit when the
// unit is the likely cause) when it is not a number or not plausible in the unit.
bool readPressure(TextTable& rows, const CsvImportOptions& o, double t, ReadResult& r) {
  double v = 0.0;
  if (!rows.number("p", v)) return false;
  const std::string why = implausiblePressure(v, o.pressure, "");
  if (!why.empty()) {
    r.setting = ReadResult::Setting::kPressureUnit;
    return rows.fail(why);
  }
  PressureSample p;
  p.t = t;
  p.pressure = v * toPascal(o.pressure);
  r.pressures.push_back(p);
  return true;
}

// One CSV table with the columns `own` (of kCsvFieldNames; the file's names through o.columns), of
// which t and the first triad are required, the other triads and p read where the file has them.
ReadResult readCsvTable(const std::string& path, const CsvImportOptions& o,
                        const std::vector<std::string>& own) {
  ReadResult r;
  std::ifstream in;
  const auto table = openTable(path, o, own, "t,ax,ay,az[,gx,gy,gz][,mx,my,mz][,p]", in, r);
  if (!table) return r;
  TextTable& rows = *table;
  // own = t, then triads, then perhaps p: "t, ax ay az" needed, the rest optional.
  auto triad = [&](std::size_t k) { return own[k] + " " + own[k + 1] + " " + own[k + 2]; };
  const std::string needs = own[0] + ", " + triad(1);
  std::string optional;
  std::size_t k = 4;
  for (; k + 2 < own.size(); k += 3) optional += (optional.empty() ? "" : ", ") + triad(k);
  if (k < own.size()) optional += (optional.empty() ? "" : ", ") + own[k];
  for (std::size_t i = 0; i < 4; ++i) {
    if (!(i == 0 && o.row_rate > 0.0) &&
        !rows.require({own[i]}, "needs " + needs +
                                    (optional.empty() ? "" : "; optional " + optional) +
                                    "; other header names are given as NAME=HEADER")) {
      r.error = rows.error();
      return r;
    }
  }
  bool has_accel = false;
  auto group = [&](const char* a, const char* b, const char* c, bool& present) {
    const int n = rows.has(a) + rows.has(b) + rows.has(c);
    present = n == 3;
    if (n != 0 && n != 3) {
      r.error =
          rows.at() + "columns " + a + " " + b + " " + c + " must all be present or all absent";
      return false;
    }
    return true;
  };
  if (!group("ax", "ay", "az", has_accel) || !group("gx", "gy", "gz", r.has_gyro) ||
      !group("mx", "my", "mz", r.has_mag))
    return r;
  const bool has_pressure = rows.has("p");
  const double kt = unitsPerSecond(o.time);
  const double ka = toMetresPerSecond2(o.accel);
  const double kg = toRadiansPerSecond(o.gyro);
  const double km = toTesla(o.mag);
  std::size_t without_pressure = 0, repeated = 0;
  // Repeated rows are recognised where a row is samples only (a p would need its own check).
  const bool repeats = o.drop_repeated_rows && !has_pressure;
  while (rows.next()) {
    ImuSample s;
    s.has_device_time = true;
    if (o.row_rate > 0.0) {  // no usable time column: the row's number at the nominal rate
      s.t = static_cast<double>(r.samples.size()) / o.row_rate;
    } else if (!readTime(rows, kt, r.samples.empty() ? nullptr : &r.samples.back().t, s.t,
                         repeats)) {
      break;
    }
    if (has_accel) {
      if (!rows.numbers("ax", "ay", "az", s.accel.data())) break;
      s.accel *= ka;
    }
    if (r.has_gyro) {
      if (!rows.numbers("gx", "gy", "gz", s.gyro.data())) break;
      s.has_gyro = true;
      s.gyro *= kg;
    }
    if (r.has_mag) {
      if (!rows.numbers("mx", "my", "mz", s.mag.data())) break;
      s.has_mag = true;
      s.mag *= km;
    }
    if (repeats && !r.samples.empty() && s.t == r.samples.back().t) {
      const ImuSample& b = r.samples.back();
      if (!repeatsPrevious(rows, s.accel == b.accel && s.gyro == b.gyro && s.mag == b.mag, s.t))
        break;
      ++repeated;
      continue;
    }
    // An empty p: a row between two barometer readings (one file of sensors at their own rates).
    if (has_pressure && rows.cell("p").empty()) {
      ++without_pressure;
    } else if (has_pressure && !readPressure(rows, o, s.t, r)) {
      break;
    }
    r.samples.push_back(s);
  }
  if (!rowsRead(rows, r)) return r;
  if (r.samples.empty()) {
    r.error = path + ": no samples after the header";
    return r;
  }
  if (without_pressure > 0)
    r.notes.push_back(std::to_string(without_pressure) + " rows with an empty p (no reading)");
  if (repeated > 0) r.notes.push_back(repeatedNote(repeated));
  r.ok = true;
  return r;
}

// A barometer's own file: t and p, both required.
ReadResult readPressureTable(const std::string& path, const CsvImportOptions& o) {
  ReadResult r;
  std::ifstream in;
  const auto table = openTable(path, o, {"t", "p"}, "t,p", in, r);
  if (!table) return r;
  TextTable& rows = *table;
  if (!rows.require({"t", "p"},
                    "a pressure file needs t, p; other header names are given as NAME=HEADER")) {
    r.error = rows.error();
    return r;
  }
  const double kt = unitsPerSecond(o.time);
  std::size_t repeated = 0;
  while (rows.next()) {
    double t = 0.0;
    const std::size_t before = r.pressures.size();
    if (!readTime(rows, kt, r.pressures.empty() ? nullptr : &r.pressures.back().t, t,
                  o.drop_repeated_rows) ||
        !readPressure(rows, o, t, r))
      break;
    if (before > 0 && t == r.pressures[before - 1].t) {
      if (!repeatsPrevious(rows, r.pressures.back().pressure == r.pressures[before - 1].pressure,
                           t))
        break;
      r.pressures.pop_back();
      ++repeated;
    }
  }
  if (!rowsRead(rows, r)) return r;
  if (repeated > 0) r.notes.push_back(repeatedNote(repeated));
  if (r.pressures.empty()) {
    r.error = path + ": no readings after the header";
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
  if (o.pressure_file.empty()) own.push_back("p");
  ReadResult r = readCsvTable(path, o, own);
  if (!r.ok) return r;
  auto fail = [&](const ReadResult& other) {
    r.ok = false;
    r.error = other.error;
    r.setting = other.setting;
    return false;
  };
  auto merge = [&](const std::string& file, const std::vector<std::string>& columns, bool& has,
                   Eigen::Vector3d ImuSample::*field, bool ImuSample::*present, bool drop) {
    if (file.empty()) return true;
    const ReadResult other = readCsvTable(file, o, columns);
    if (!other.ok) return fail(other);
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
  if (!o.pressure_file.empty()) {
    ReadResult p = readPressureTable(o.pressure_file, o);
    if (!p.ok) {
      fail(p);
      return r;
    }
    for (const std::string& note : p.notes) r.notes.push_back(o.pressure_file + ": " + note);
    r.pressures = std::move(p.pressures);
  }
  if (!r.pressures.empty())
    r.notes.push_back(std::to_string(r.pressures.size()) + " pressure readings (p, from " +
                      (o.pressure_file.empty() ? path : o.pressure_file) + ")");
  if (!r.has_gyro) r.notes.push_back("no gyro columns: accelerometer-only recording");
  return r;
}

}  // namespace pdr_driver
