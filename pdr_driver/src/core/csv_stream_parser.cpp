#include "pdr_driver/csv_stream_parser.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace pdr_driver {

bool parseCsvSampleLine(const std::string& line, ImuSample& s, std::string& error) {
  double v[10];
  int n = 0;
  const char* p = line.c_str();
  while (true) {
    if (n == 10) {
      error = "more than 10 fields";
      return false;
    }
    char* end = nullptr;
    errno = 0;
    v[n] = std::strtod(p, &end);
    if (end == p || errno == ERANGE || !std::isfinite(v[n])) {
      error = "field " + std::to_string(n + 1) + " is not a finite number";
      return false;
    }
    ++n;
    while (*end == ' ' || *end == '\t') ++end;
    if (*end == '\0') break;
    if (*end != ',') {
      error = "unexpected character after field " + std::to_string(n);
      return false;
    }
    p = end + 1;
  }
  if (n != 7 && n != 10) {
    error = "expected 7 or 10 fields, got " + std::to_string(n);
    return false;
  }
  s = ImuSample();
  s.t = v[0];
  s.has_device_time = true;
  s.accel = Eigen::Vector3d(v[1], v[2], v[3]);
  s.has_gyro = true;
  s.gyro = Eigen::Vector3d(v[4], v[5], v[6]);
  if (n == 10) {
    s.has_mag = true;
    s.mag = Eigen::Vector3d(v[7], v[8], v[9]) * 1e-6;
  }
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
  if (c0 == '#' || std::isalpha(static_cast<unsigned char>(c0))) {
    ++counters_.unknown_frames;
    return;
  }
  ImuSample s;
  std::string error;
  if (!parseCsvSampleLine(line, s, error)) {
    ++counters_.checksum_errors;
    last_error_ = error;
    return;
  }
  // A small step back is a corrupt line; a large one (> 1 s) is the sketch restarting its clock.
  if (have_last_t_ && s.t <= last_t_ && last_t_ - s.t < 1.0) {
    ++counters_.checksum_errors;
    last_error_ = "time does not increase";
    return;
  }
  have_last_t_ = true;
  last_t_ = s.t;
  ++counters_.frames;
  ++counters_.samples;
  out.emplace_back(s);
}

}  // namespace pdr_driver
