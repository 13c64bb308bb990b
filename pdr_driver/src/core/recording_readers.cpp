#include "pdr_driver/recording_readers.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "pdr_driver/witmotion.h"

namespace pdr_driver {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Comma-separated fields, each trimmed; a field may be quoted ("Time (s)", with "" for a quote
// inside), as spreadsheet and phone-app exports write them.
std::vector<std::string> splitComma(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false, was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"' && trim(cur).empty()) {
      quoted = was_quoted = true;
      cur.clear();
    } else if (c == ',') {
      out.push_back(was_quoted ? cur : trim(cur));
      cur.clear();
      was_quoted = false;
    } else if (!was_quoted || (c != ' ' && c != '\t' && c != '\r')) {
      cur += c;
    }
  }
  out.push_back(was_quoted ? cur : trim(cur));
  return out;
}

std::vector<std::string> split(const std::string& line, bool comma) {
  std::vector<std::string> out;
  if (comma) {
    out = splitComma(line);
  } else {
    std::istringstream in(line);
    std::string cur;
    while (in >> cur) out.push_back(cur);
  }
  return out;
}

bool toDouble(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE && std::isfinite(v);
}

std::string where(const std::string& path, std::size_t line) {
  return path + ":" + std::to_string(line) + ": ";
}

// The data rows of a table below its header: blank lines are counted and skipped, every row
// must have the header's width, and fields are read by column name. Every error names the
// file, the line and the column, and is left in the ReadResult.
class DataRows {
 public:
  DataRows(std::istream& in, const std::string& path, const std::vector<std::string>& header,
           const std::map<std::string, std::size_t>& columns, bool comma, ReadResult& result)
      : in_(in), path_(path), header_(header), columns_(columns), comma_(comma), r_(result) {}

  // The next row; false at the end of the file or on a row of the wrong width (r.error set).
  bool next() {
    std::string line;
    while (std::getline(in_, line)) {
      ++r_.lines;
      const std::string t = trim(line);
      if (t.empty()) {
        ++r_.blank_lines;
        continue;
      }
      fields_ = split(t, comma_);
      if (fields_.size() == header_.size()) return true;
      return fail("expected " + std::to_string(header_.size()) + " fields as in the header, got " +
                  std::to_string(fields_.size()));
    }
    return false;
  }

  const std::string& field(const std::string& column) const { return fields_[columns_.at(column)]; }

  bool get(const std::string& column, double& v) {
    const std::size_t i = columns_.at(column);
    if (toDouble(fields_[i], v)) return true;
    return fail("column " + header_[i] + ": '" + fields_[i] + "' is not a finite number");
  }

  bool getVector(const char* x, const char* y, const char* z, Eigen::Vector3d& v) {
    return get(x, v.x()) && get(y, v.y()) && get(z, v.z());
  }

  bool fail(const std::string& message) {
    r_.error = where(path_, r_.lines) + message;
    return false;
  }

 private:
  std::istream& in_;
  const std::string& path_;
  const std::vector<std::string>& header_;
  const std::map<std::string, std::size_t>& columns_;
  const bool comma_;
  ReadResult& r_;
  std::vector<std::string> fields_;
};

// The columns of readImuCsv.
const char* const kColumns[] = {"t", "ax", "ay", "az", "gx", "gy", "gz", "mx", "my", "mz"};

// Time units per second; t is divided by it (a correctly rounded division gives the same double
// as the decimal seconds would: 1574559495401 ms -> 1574559495.401 s).
double unitsPerSecond(CsvImportOptions::TimeUnit unit) {
  switch (unit) {
    case CsvImportOptions::TimeUnit::kMilliseconds:
      return 1e3;
    case CsvImportOptions::TimeUnit::kMicroseconds:
      return 1e6;
    case CsvImportOptions::TimeUnit::kNanoseconds:
      return 1e9;
    case CsvImportOptions::TimeUnit::kSeconds:
      break;
  }
  return 1.0;
}

}  // namespace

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
  using O = CsvImportOptions;
  auto choose = [&](const auto& table, auto& field) {
    const auto it = table.find(value);
    if (it != table.end()) {
      field = it->second;
      return true;
    }
    std::string allowed;
    for (const auto& kv : table) allowed += (allowed.empty() ? "" : ", ") + kv.first;
    *error = flag + " '" + value + "' unknown (" + allowed + ")";
    return true;
  };
  error->clear();
  if (flag == "--time-unit") {
    static const std::map<std::string, O::TimeUnit> t = {{"s", O::TimeUnit::kSeconds},
                                                         {"ms", O::TimeUnit::kMilliseconds},
                                                         {"us", O::TimeUnit::kMicroseconds},
                                                         {"ns", O::TimeUnit::kNanoseconds}};
    return choose(t, options.time);
  }
  if (flag == "--accel-unit") {
    static const std::map<std::string, O::AccelUnit> t = {{"mps2", O::AccelUnit::kMps2},
                                                          {"g", O::AccelUnit::kG}};
    return choose(t, options.accel);
  }
  if (flag == "--gyro-unit") {
    static const std::map<std::string, O::GyroUnit> t = {{"rads", O::GyroUnit::kRadPerSec},
                                                         {"degs", O::GyroUnit::kDegPerSec}};
    return choose(t, options.gyro);
  }
  if (flag == "--mag-unit") {
    static const std::map<std::string, O::MagUnit> t = {
        {"uT", O::MagUnit::kMicroTesla}, {"T", O::MagUnit::kTesla}, {"gauss", O::MagUnit::kGauss}};
    return choose(t, options.mag);
  }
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
  else if (std::find(std::begin(kColumns), std::end(kColumns), name) == std::end(kColumns))
    *error = "--column '" + value + "': '" + name +
             "' is not a column name (t, ax ay az, gx gy gz, mx my mz)";
  else if (options.columns.count(name))
    *error = "--column '" + value + "': " + name + " is given twice";
  else
    options.columns[name] = header;
  return true;
}

namespace {

// One CSV table with the columns `own` (of kColumns; the file's names through o.columns), of which
// t and the first triad are required, the other triads read where the file has them.
ReadResult readCsvTable(const std::string& path, const CsvImportOptions& o,
                        const std::vector<std::string>& own) {
  ReadResult r;
  std::ifstream in(path);
  if (!in) {
    r.error = path + ": cannot open (" + std::string(std::strerror(errno)) + ")";
    return r;
  }
  std::string line;
  // Header: the first non-empty line.
  while (std::getline(in, line)) {
    ++r.lines;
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
  const double ka = o.accel == CsvImportOptions::AccelUnit::kG ? kStandardGravity : 1.0;
  const double kg = o.gyro == CsvImportOptions::GyroUnit::kDegPerSec ? M_PI / 180.0 : 1.0;
  const double km = o.mag == CsvImportOptions::MagUnit::kMicroTesla ? 1e-6
                    : o.mag == CsvImportOptions::MagUnit::kGauss    ? 1e-4
                                                                    : 1.0;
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

// Puts the triad `field` of a separately sampled file onto the main samples' stamps by linear
// interpolation between the two samples around each stamp. A stamp outside the file's span, or
// between two of its samples further apart than 5 median intervals (a gap, not a rate), gets
// none: `drop` removes such main samples (the gyro: the rows would be accelerometer-only in the
// middle of a recording), otherwise the triad is marked absent there. Both are counted in notes.
void mergeTriad(ReadResult& main, const ReadResult& other, const std::string& other_path,
                Eigen::Vector3d ImuSample::*field, bool ImuSample::*present, bool drop) {
  const std::vector<ImuSample>& o = other.samples;
  std::vector<double> dts;
  for (std::size_t k = 1; k < o.size(); ++k) dts.push_back(o[k].t - o[k - 1].t);
  double max_gap = 0.0;
  if (!dts.empty()) {
    std::nth_element(dts.begin(), dts.begin() + dts.size() / 2, dts.end());
    max_gap = 5.0 * dts[dts.size() / 2];
  }
  std::vector<ImuSample> kept;
  kept.reserve(main.samples.size());
  std::size_t outside = 0, in_gaps = 0, j = 0;
  for (ImuSample s : main.samples) {
    // j: the last sample at or before s.t.
    while (j + 1 < o.size() && o[j + 1].t <= s.t) ++j;
    bool ok = false;
    if (s.t < o.front().t || s.t > o.back().t) {
      ++outside;
    } else if (o[j].t == s.t) {
      s.*field = o[j].*field;
      ok = true;
    } else if (o[j + 1].t - o[j].t <= max_gap) {
      const double w = (s.t - o[j].t) / (o[j + 1].t - o[j].t);
      s.*field = (1.0 - w) * (o[j].*field) + w * (o[j + 1].*field);
      ok = true;
    } else {
      ++in_gaps;
    }
    s.*present = ok;
    if (ok || !drop) kept.push_back(s);
  }
  const std::string what = drop ? " samples dropped" : " samples without it";
  if (outside > 0)
    main.notes.push_back(other_path + ": " + std::to_string(outside) + what +
                         " outside its time span");
  if (in_gaps > 0)
    main.notes.push_back(other_path + ": " + std::to_string(in_gaps) + what +
                         " in its gaps (longer than 5 median intervals)");
  main.samples.swap(kept);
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

ReadResult readXsensText(const std::string& path, const XsensImportOptions& o) {
  ReadResult r;
  std::ifstream in(path);
  if (!in) {
    r.error = path + ": cannot open (" + std::string(std::strerror(errno)) + ")";
    return r;
  }
  std::string line;
  if (!std::getline(in, line)) {
    r.error = path + ": empty file";
    return r;
  }
  ++r.lines;
  {
    const std::string l = trim(line);
    const std::string key = "Acquisition frequency:";
    double f = 0.0;
    std::istringstream s(l.substr(std::min(l.size(), key.size())));
    std::string unit;
    if (l.compare(0, key.size(), key) != 0 || !(s >> f) || !(s >> unit) || unit != "Hz" ||
        !(f > 0.0) || f > 10000.0) {
      r.error = where(path, 1) + "expected 'Acquisition frequency: <f> Hz', got '" + l + "'";
      return r;
    }
    r.rate = f;
  }
  if (!std::getline(in, line)) {
    r.error = where(path, 2) + "missing the column header";
    return r;
  }
  ++r.lines;
  const std::vector<std::string> header = split(trim(line), false);
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  for (const char* need : {"PacketCounter", "Acc_X", "Acc_Y", "Acc_Z", "Gyr_X", "Gyr_Y", "Gyr_Z"}) {
    if (!col.count(need)) {
      r.error = where(path, 2) + "header has no column '" + need + "'";
      return r;
    }
  }
  r.has_gyro = true;
  const bool mag_cols = col.count("Mag_X") && col.count("Mag_Y") && col.count("Mag_Z");
  r.has_mag = mag_cols && o.mag_field_tesla > 0.0;
  if (mag_cols && !r.has_mag)
    r.notes.push_back(
        "normalised Mag_X/Y/Z not imported (give the local field strength to scale "
        "them to tesla)");
  bool started = false;
  uint64_t last_unwrapped = 0;
  uint32_t last_raw = 0;
  DataRows rows(in, path, header, col, false, r);
  while (rows.next()) {
    double counter;
    if (!rows.get("PacketCounter", counter)) return r;
    if (counter < 0 || counter > 65535 || counter != std::floor(counter)) {
      rows.fail("PacketCounter '" + rows.field("PacketCounter") +
                "' is not an integer in 0..65535");
      return r;
    }
    const auto raw = static_cast<uint32_t>(counter);
    uint64_t unwrapped = raw;
    if (started) {
      const uint32_t step = (raw - last_raw) & 0xFFFFu;
      if (step == 0 || step > 0x8000u) {
        rows.fail("PacketCounter " + std::to_string(raw) + " does not advance (previous " +
                  std::to_string(last_raw) + ")");
        return r;
      }
      unwrapped = last_unwrapped + step;
      if (step > 1) {
        ++r.gaps;
        r.missing_samples += step - 1;
      }
    }
    started = true;
    last_raw = raw;
    last_unwrapped = unwrapped;
    ImuSample s;
    s.has_device_time = true;
    s.has_sequence = true;
    s.sequence = raw;
    s.t = static_cast<double>(unwrapped) / r.rate;
    if (!rows.getVector("Acc_X", "Acc_Y", "Acc_Z", s.accel)) return r;
    if (!rows.getVector("Gyr_X", "Gyr_Y", "Gyr_Z", s.gyro)) return r;
    s.has_gyro = true;
    if (r.has_mag) {
      if (!rows.getVector("Mag_X", "Mag_Y", "Mag_Z", s.mag)) return r;
      s.has_mag = true;
      s.mag *= o.mag_field_tesla;
    }
    r.samples.push_back(s);
  }
  if (!r.error.empty()) return r;
  if (r.samples.empty()) {
    r.error = path + ": no samples after the header";
    return r;
  }
  if (r.gaps > 0)
    r.notes.push_back(std::to_string(r.missing_samples) + " missing packets in " +
                      std::to_string(r.gaps) + " gaps kept as gaps");
  r.ok = true;
  return r;
}

namespace {

// Unix time in milliseconds has 13 digits from 2001 to 2286.
constexpr std::size_t kUnixMsDigits = 13;

bool startsWithType(const std::string& field) { return field.rfind("TYPE_", 0) == 0; }

bool endsWithDigits(const std::string& s, std::size_t n) {
  return s.size() >= n && std::all_of(s.end() - static_cast<long>(n), s.end(), [](char c) {
           return std::isdigit(static_cast<unsigned char>(c)) != 0;
         });
}

// The records of one trace line: one, or more when a line ran into the next. A run-on shows as a
// TYPE_ field after the first two, whose preceding field ends with the next record's time.
bool splitRecords(const std::vector<std::string>& fields,
                  std::vector<std::vector<std::string>>& records, std::string& error) {
  records.assign(1, {});
  for (const std::string& f : fields) {
    std::vector<std::string>& cur = records.back();
    if (cur.size() >= 3 && startsWithType(f)) {
      std::string joined = cur.back();
      if (!endsWithDigits(joined, kUnixMsDigits)) {
        error = "'" + f + "' in the middle of the line, without a record time before it";
        return false;
      }
      cur.pop_back();
      const std::string time = joined.substr(joined.size() - kUnixMsDigits);
      joined.erase(joined.size() - kUnixMsDigits);
      if (!joined.empty()) cur.push_back(joined);
      records.push_back({time, f});
    } else {
      cur.push_back(f);
    }
  }
  return true;
}

}  // namespace

ReadResult readIndoorLocationTrace(const std::string& path, std::vector<Waypoint>* waypoints,
                                   const IndoorLocationOptions& o) {
  ReadResult r;
  std::ifstream in(path);
  if (!in) {
    r.error = path + ": cannot open";
    return r;
  }
  const std::string suffix = o.uncalibrated ? "_UNCALIBRATED" : "";
  const std::string accel_kind = "TYPE_ACCELEROMETER" + suffix;
  const std::string gyro_kind = "TYPE_GYROSCOPE" + suffix;
  const std::string mag_kind = "TYPE_MAGNETIC_FIELD" + suffix;
  ReadResult gyro, mag;  // their samples, merged onto the accelerometer's at the end
  std::map<std::string, std::size_t> other_kinds;
  std::map<std::string, std::string> header;
  std::size_t run_ons = 0, first_run_on = 0, repeated_stamps = 0;
  std::vector<std::vector<std::string>> records;
  std::string line, error;
  while (std::getline(in, line)) {
    ++r.lines;
    const std::string t = trim(line);
    if (t.empty()) {
      ++r.blank_lines;
      continue;
    }
    std::vector<std::string> fields;
    std::istringstream ls(t);
    for (std::string f; std::getline(ls, f, '\t');) fields.push_back(trim(f));
    if (t[0] == '#') {
      for (std::size_t k = 1; k < fields.size(); ++k) {
        const auto colon = fields[k].find(':');
        if (colon != std::string::npos)
          header[fields[k].substr(0, colon)] = fields[k].substr(colon + 1);
      }
      continue;
    }
    if (!splitRecords(fields, records, error)) {
      r.error = where(path, r.lines) + error;
      return r;
    }
    if (records.size() > 1 && run_ons++ == 0) first_run_on = r.lines;
    for (const std::vector<std::string>& rec : records) {
      if (rec.size() < 2 || rec[0].empty() || !endsWithDigits(rec[0], rec[0].size())) {
        r.error = where(path, r.lines) + "expected <Unix time ms> TYPE_<KIND> <values>, got '" +
                  (rec.empty() ? std::string() : rec[0]) + "'";
        return r;
      }
      const double time = std::strtod(rec[0].c_str(), nullptr) / 1000.0;
      const std::string& kind = rec[1];
      const bool waypoint = kind == "TYPE_WAYPOINT";
      if (kind != accel_kind && kind != gyro_kind && kind != mag_kind && !waypoint) {
        ++other_kinds[kind];
        continue;
      }
      const std::size_t values = waypoint ? 2 : 3;
      Eigen::Vector3d v = Eigen::Vector3d::Zero();
      if (rec.size() < 2 + values) {
        r.error = where(path, r.lines) + kind + ": expected " + std::to_string(values) +
                  " values, got " + std::to_string(rec.size() - 2);
        return r;
      }
      for (std::size_t k = 0; k < values; ++k) {
        if (!toDouble(rec[2 + k], v[static_cast<int>(k)])) {
          r.error = where(path, r.lines) + kind + " value " + std::to_string(k + 1) + ": '" +
                    rec[2 + k] + "' is not a finite number";
          return r;
        }
      }
      if (waypoint) {
        if (waypoints) waypoints->push_back({time, v.x(), v.y()});
        continue;
      }
      ReadResult& dest = kind == accel_kind ? r : kind == gyro_kind ? gyro : mag;
      if (!dest.samples.empty() && time <= dest.samples.back().t) {
        if (time == dest.samples.back().t) {
          ++repeated_stamps;  // a second reading at the same millisecond: the first is kept
          continue;
        }
        r.error =
            where(path, r.lines) + kind + " at " + rec[0] + " ms is earlier than the one before it";
        return r;
      }
      ImuSample s;
      s.t = time;
      s.has_device_time = true;
      if (kind == accel_kind) {
        s.accel = v;
      } else if (kind == gyro_kind) {
        s.gyro = v;
      } else {
        s.mag = v * 1e-6;  // uT -> T
      }
      dest.samples.push_back(s);
    }
  }
  if (r.samples.empty()) {
    r.error = path + ": no " + accel_kind + " lines";
    return r;
  }
  std::string about;
  for (const char* key : {"SiteName", "SiteID", "FloorName", "Brand", "Model"}) {
    const auto it = header.find(key);
    if (it != header.end())
      about += std::string(about.empty() ? "" : ", ") + key + " " + it->second;
  }
  if (!about.empty()) r.notes.push_back("trace header: " + about);
  if (run_ons > 0)
    r.notes.push_back(std::to_string(run_ons) +
                      " lines ran into the next one and were split (first: line " +
                      std::to_string(first_run_on) + ")");
  if (repeated_stamps > 0)
    r.notes.push_back(std::to_string(repeated_stamps) +
                      " readings at the same millisecond as the one before them left out");
  for (const auto& [kind, count] : other_kinds)
    r.notes.push_back(kind + ": " + std::to_string(count) + " lines not imported");
  if (!gyro.samples.empty()) {
    mergeTriad(r, gyro, path + " (" + gyro_kind + ")", &ImuSample::gyro, &ImuSample::has_gyro,
               true);
    r.has_gyro = true;
    if (r.samples.empty()) {
      r.error = path + ": no " + accel_kind + " reading inside the span of the " + gyro_kind +
                " readings";
      return r;
    }
  } else {
    r.notes.push_back("no " + gyro_kind + " lines: accelerometer-only recording");
  }
  if (!mag.samples.empty()) {
    mergeTriad(r, mag, path + " (" + mag_kind + ")", &ImuSample::mag, &ImuSample::has_mag, false);
    r.has_mag = true;
  }
  r.ok = true;
  return r;
}

ReadResult readByteLog(const std::string& path, StreamParser& parser, double rate) {
  ReadResult r;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    r.error = path + ": cannot open (" + std::string(std::strerror(errno)) + ")";
    return r;
  }
  std::vector<Message> msgs;
  std::vector<uint8_t> buf(1 << 16);
  while (in) {
    in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size()));
    const std::streamsize n = in.gcount();
    if (n > 0) parser.feed(buf.data(), static_cast<std::size_t>(n), msgs);
  }
  r.counters = parser.counters();
  r.gaps = r.counters.sequence_gaps;
  r.missing_samples = r.counters.frames_lost;
  r.rate = rate;
  bool first = true;
  double t0 = 0.0;
  std::size_t index = 0;
  for (const auto& m : msgs) {
    if (const auto* mag = std::get_if<MagSample>(&m)) {
      // WitMotion: the field of the period whose sample came last.
      if (!r.samples.empty()) {
        r.samples.back().has_mag = true;
        r.samples.back().mag = mag->mag;
        r.has_mag = true;
      }
      continue;
    }
    const auto* s = std::get_if<ImuSample>(&m);
    if (s == nullptr) continue;
    ImuSample x = *s;
    if (x.has_device_time) {
      if (first) t0 = x.t;
      x.t -= t0;
    } else {
      if (!(rate > 0.0)) {
        r.error = path + ": the samples carry no device time; a rate is needed to place them";
        return r;
      }
      x.t = static_cast<double>(index) / rate;
      x.has_device_time = true;
    }
    if (!r.samples.empty() && x.t <= r.samples.back().t) {
      r.error = path + ": sample " + std::to_string(index) + " goes back in device time";
      return r;
    }
    first = false;
    ++index;
    r.has_gyro = r.has_gyro || x.has_gyro;
    r.has_mag = r.has_mag || x.has_mag;
    r.samples.push_back(x);
  }
  if (r.samples.empty()) {
    r.error = path + ": no valid frame found (" + std::to_string(r.counters.bytes) + " bytes, " +
              std::to_string(r.counters.checksum_errors) + " checksum errors)";
    return r;
  }
  if (r.counters.checksum_errors > 0 || r.counters.bytes_skipped > 0)
    r.notes.push_back(std::to_string(r.counters.checksum_errors) + " checksum errors, " +
                      std::to_string(r.counters.bytes_skipped) + " bytes skipped");
  r.ok = true;
  return r;
}

}  // namespace pdr_driver
