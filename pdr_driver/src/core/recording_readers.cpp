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

std::vector<std::string> split(const std::string& line, bool comma) {
  std::vector<std::string> out;
  if (comma) {
    std::string cur;
    std::istringstream in(line);
    while (std::getline(in, cur, ',')) out.push_back(trim(cur));
    if (!line.empty() && line.back() == ',') out.push_back("");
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

}  // namespace

ReadResult readImuCsv(const std::string& path, const CsvImportOptions& o) {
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
  std::map<std::string, std::size_t> col;
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string name = lower(header[i]);
    if (col.count(name)) {
      r.error = where(path, r.lines) + "column '" + header[i] + "' appears twice";
      return r;
    }
    col[name] = i;
  }
  for (const char* need : {"t", "ax", "ay", "az"}) {
    if (!col.count(need)) {
      r.error = where(path, r.lines) + "header has no column '" + need +
                "' (needs t, ax, ay, az; optional gx gy gz, mx my mz)";
      return r;
    }
  }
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
  if (!group("gx", "gy", "gz", r.has_gyro) || !group("mx", "my", "mz", r.has_mag)) return r;
  for (const auto& h : header) {
    static const char* known[] = {"t", "ax", "ay", "az", "gx", "gy", "gz", "mx", "my", "mz"};
    if (std::find_if(std::begin(known), std::end(known),
                     [&](const char* k) { return lower(h) == k; }) == std::end(known))
      r.notes.push_back("column '" + h + "' ignored");
  }
  if (!r.has_gyro) r.notes.push_back("no gyro columns: accelerometer-only recording");
  const double ka = o.accel == CsvImportOptions::AccelUnit::kG ? kStandardGravity : 1.0;
  const double kg = o.gyro == CsvImportOptions::GyroUnit::kDegPerSec ? M_PI / 180.0 : 1.0;
  const double km = o.mag == CsvImportOptions::MagUnit::kMicroTesla ? 1e-6
                    : o.mag == CsvImportOptions::MagUnit::kGauss    ? 1e-4
                                                                    : 1.0;
  std::vector<std::string> names(header.size());
  for (std::size_t i = 0; i < header.size(); ++i) names[i] = header[i];
  while (std::getline(in, line)) {
    ++r.lines;
    const std::string t = trim(line);
    if (t.empty()) {
      ++r.blank_lines;
      continue;
    }
    const std::vector<std::string> f = split(t, comma);
    if (f.size() != header.size()) {
      r.error = where(path, r.lines) + "expected " + std::to_string(header.size()) +
                " fields as in the header, got " + std::to_string(f.size());
      return r;
    }
    auto get = [&](const char* name, double& v) {
      const std::size_t i = col.at(name);
      if (!toDouble(f[i], v)) {
        r.error =
            where(path, r.lines) + "column " + names[i] + ": '" + f[i] + "' is not a finite number";
        return false;
      }
      return true;
    };
    ImuSample s;
    s.has_device_time = true;
    double v[3];
    if (!get("t", s.t)) return r;
    if (!r.samples.empty() && s.t <= r.samples.back().t) {
      r.error = where(path, r.lines) + "t = " + f[col.at("t")] +
                " does not increase (previous sample at " + std::to_string(r.samples.back().t) +
                ")";
      return r;
    }
    if (!get("ax", v[0]) || !get("ay", v[1]) || !get("az", v[2])) return r;
    s.accel = Eigen::Vector3d(v[0], v[1], v[2]) * ka;
    if (r.has_gyro) {
      if (!get("gx", v[0]) || !get("gy", v[1]) || !get("gz", v[2])) return r;
      s.has_gyro = true;
      s.gyro = Eigen::Vector3d(v[0], v[1], v[2]) * kg;
    }
    if (r.has_mag) {
      if (!get("mx", v[0]) || !get("my", v[1]) || !get("mz", v[2])) return r;
      s.has_mag = true;
      s.mag = Eigen::Vector3d(v[0], v[1], v[2]) * km;
    }
    r.samples.push_back(s);
  }
  if (r.samples.empty()) {
    r.error = path + ": no samples after the header";
    return r;
  }
  r.ok = true;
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
  while (std::getline(in, line)) {
    ++r.lines;
    const std::string t = trim(line);
    if (t.empty()) {
      ++r.blank_lines;
      continue;
    }
    const std::vector<std::string> f = split(t, false);
    if (f.size() != header.size()) {
      r.error = where(path, r.lines) + "expected " + std::to_string(header.size()) +
                " fields as in the header, got " + std::to_string(f.size());
      return r;
    }
    auto get = [&](const char* name, double& v) {
      const std::size_t i = col.at(name);
      if (!toDouble(f[i], v)) {
        r.error =
            where(path, r.lines) + "column " + name + ": '" + f[i] + "' is not a finite number";
        return false;
      }
      return true;
    };
    double counter;
    if (!get("PacketCounter", counter)) return r;
    if (counter < 0 || counter > 65535 || counter != std::floor(counter)) {
      r.error = where(path, r.lines) + "PacketCounter '" + f[col.at("PacketCounter")] +
                "' is not an integer in 0..65535";
      return r;
    }
    const auto raw = static_cast<uint32_t>(counter);
    uint64_t unwrapped = raw;
    if (started) {
      const uint32_t step = (raw - last_raw) & 0xFFFFu;
      if (step == 0 || step > 0x8000u) {
        r.error = where(path, r.lines) + "PacketCounter " + std::to_string(raw) +
                  " does not advance (previous " + std::to_string(last_raw) + ")";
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
    double v[3];
    if (!get("Acc_X", v[0]) || !get("Acc_Y", v[1]) || !get("Acc_Z", v[2])) return r;
    s.accel = Eigen::Vector3d(v[0], v[1], v[2]);
    if (!get("Gyr_X", v[0]) || !get("Gyr_Y", v[1]) || !get("Gyr_Z", v[2])) return r;
    s.has_gyro = true;
    s.gyro = Eigen::Vector3d(v[0], v[1], v[2]);
    if (r.has_mag) {
      if (!get("Mag_X", v[0]) || !get("Mag_Y", v[1]) || !get("Mag_Z", v[2])) return r;
      s.has_mag = true;
      s.mag = Eigen::Vector3d(v[0], v[1], v[2]) * o.mag_field_tesla;
    }
    r.samples.push_back(s);
  }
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
