#include "pdr_driver/csv_stream_parser.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "pdr_driver/csv_units.h"
#include "pdr_driver/decimal_number.h"
#include "pdr_driver/printable_text.h"

namespace pdr_driver {

namespace {

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// Whether the layout's last three fields are mx my mz (then a line may leave them out).
bool magTrails(const std::vector<int>& f) {
  const std::size_t n = f.size();
  if (n < 3) return false;
  int seen = 0;
  for (std::size_t i = n - 3; i < n; ++i) seen += (f[i] >= 7 && f[i] <= 9) ? 1 : 0;
  return seen == 3;
}

}  // namespace

bool parseCsvColumns(const std::string& list, CsvLayout& layout, std::string& error) {
  std::vector<int> fields;
  int count[kCsvFieldCount] = {};
  std::size_t start = 0;
  while (true) {
    const auto comma = list.find(',', start);
    const std::string name = trimmed(list.substr(start, comma - start));
    int index = -1;
    if (name != "-") {
      for (int k = 0; k < kCsvFieldCount; ++k)
        if (name == kCsvFieldNames[k]) index = k;
      if (index < 0) {
        error =
            "'" + name + "' is not a column name (t, ax ay az, gx gy gz, mx my mz, p, - to skip)";
        return false;
      }
      if (++count[index] > 1) {
        error = name + " is given twice";
        return false;
      }
    }
    fields.push_back(index);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  for (int first : {1, 4, 7}) {
    const int n = count[first] + count[first + 1] + count[first + 2];
    if (n != 0 && n != 3) {
      error = std::string("the triad ") + kCsvFieldNames[first] + " " + kCsvFieldNames[first + 1] +
              " " + kCsvFieldNames[first + 2] + " is incomplete (all three or none)";
      return false;
    }
  }
  if (count[1] == 0) {
    error = "ax ay az are required";
    return false;
  }
  layout.fields = fields;
  return true;
}

bool parseCsvLine(const std::string& line, CsvLine& values, std::string& error,
                  const CsvLayout& layout) {
  std::vector<std::string> text;
  std::size_t start = 0;
  while (true) {
    const auto d = line.find(layout.delimiter, start);
    text.push_back(line.substr(start, d - start));
    if (d == std::string::npos) break;
    start = d + 1;
  }
  const std::size_t full = layout.fields.size();
  const bool short_ok = magTrails(layout.fields);
  if (text.size() != full && !(short_ok && text.size() + 3 == full)) {
    error = "expected " + (short_ok ? std::to_string(full - 3) + " or " : std::string()) +
            std::to_string(full) + " fields, got " + std::to_string(text.size());
    return false;
  }
  double v[kCsvFieldCount] = {};
  bool has[kCsvFieldCount] = {};
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int k = layout.fields[i];
    if (k < 0) continue;
    const std::string f = trimmed(text[i]);
    if (k == kCsvPressureField && f.empty()) continue;  // no barometer reading on this line
    char* end = nullptr;
    errno = 0;
    v[k] = std::strtod(f.c_str(), &end);
    if (!isDecimalNumber(f) || *end != '\0' || errno == ERANGE || !std::isfinite(v[k])) {
      error = "field " + std::to_string(i + 1) + " (" + kCsvFieldNames[k] + ") '" +
              printable(f, kQuotedBytes) + "' is not a finite number";
      return false;
    }
    has[k] = true;
    if (k == kCsvPressureField) {
      const std::string why = implausiblePressure(v[k], layout.pressure_unit, "~csv_pressure_unit");
      if (!why.empty()) {
        error = "field " + std::to_string(i + 1) + " (p): " + why;
        return false;
      }
    }
  }
  values = CsvLine();
  values.has_pressure = has[kCsvPressureField];
  values.pressure = v[kCsvPressureField] * toPascal(layout.pressure_unit);
  ImuSample& s = values.sample;
  s.has_device_time = has[0];
  s.t = v[0] / layout.time_units_per_second;
  s.accel = Eigen::Vector3d(v[1], v[2], v[3]) * layout.accel_scale;
  s.has_gyro = has[4];
  if (s.has_gyro) s.gyro = Eigen::Vector3d(v[4], v[5], v[6]) * layout.gyro_scale;
  s.has_mag = has[7];
  if (s.has_mag) s.mag = Eigen::Vector3d(v[7], v[8], v[9]) * layout.mag_scale;
  if (!std::isfinite(s.t) || !s.accel.allFinite() || !s.gyro.allFinite() || !s.mag.allFinite()) {
    error = "a value overflows in SI units";
    return false;
  }
  return true;
}

bool parseCsvSampleLine(const std::string& line, ImuSample& sample, std::string& error,
                        const CsvLayout& layout) {
  CsvLine values;
  if (!parseCsvLine(line, values, error, layout)) return false;
  sample = values.sample;
  return true;
}

void CsvStreamParser::reset() {
  line_.clear();
  overflow_ = false;
}

void CsvStreamParser::feed(const uint8_t* data, std::size_t size, std::vector<Message>& out) {
  counters_.bytes += size;
  const char* p = reinterpret_cast<const char*>(data);
  const char* const end = p + size;
  while (p < end) {
    // The next line end (either CR or LF ends a line; the empty line between CR and LF is
    // ignored).
    const char* nl = p;
    while (nl < end && *nl != '\n' && *nl != '\r') ++nl;
    const std::size_t n = static_cast<std::size_t>(nl - p);
    if (overflow_) {
      counters_.bytes_skipped += n;
    } else if (line_.size() + n > kMaxLine) {
      // No newline for too long: binary garbage or the wrong protocol. Drop until the next one.
      overflow_ = true;
      ++counters_.resyncs;
      counters_.bytes_skipped += line_.size() + n;
      line_.clear();
    } else {
      line_.append(p, n);
    }
    if (nl == end) break;
    if (overflow_) {
      overflow_ = false;
      line_.clear();
    } else if (!line_.empty()) {
      finishLine(out);
    }
    p = nl + 1;
  }
}

void CsvStreamParser::finishLine(std::vector<Message>& out) {
  std::string& line = line_;
  struct Clear {
    std::string& s;
    ~Clear() { s.clear(); }
  } clear{line_};
  const auto first = line.find_first_not_of(" \t");
  if (first == std::string::npos) return;
  const char c0 = line[first];
  const bool first_skipped = !layout_.fields.empty() && layout_.fields[0] < 0;
  if (c0 == '#' || (!first_skipped && std::isalpha(static_cast<unsigned char>(c0)))) {
    ++counters_.unknown_frames;
    return;
  }
  CsvLine values;
  const ImuSample& s = values.sample;
  std::string error;
  if (!parseCsvLine(line, values, error, layout_)) {
    ++counters_.checksum_errors;
    last_error_ = error;
    return;
  }
  // A small step back is a corrupt line; a large one (> 1 s) is the sketch restarting its clock.
  if (s.has_device_time && have_last_t_ && s.t <= last_t_ && last_t_ - s.t < 1.0) {
    ++counters_.checksum_errors;
    last_error_ = "time does not increase";
    return;
  }
  have_last_t_ = s.has_device_time;
  last_t_ = s.t;
  ++counters_.frames;
  ++counters_.samples;
  out.emplace_back(s);
  if (values.has_pressure) {
    PressureSample p;
    p.pressure = values.pressure;
    out.emplace_back(p);
  }
}

}  // namespace pdr_driver
