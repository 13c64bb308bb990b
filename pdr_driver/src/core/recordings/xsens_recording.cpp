// Xsens MT Manager text exports (readXsensText).
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>

#include "pdr_driver/printable_text.h"
#include "pdr_driver/recording_readers.h"
#include "recordings/text_table.h"

namespace pdr_driver {
using namespace text;

ReadResult readXsensText(const std::string& path, const XsensImportOptions& o) {
  ReadResult r;
  std::ifstream in(path);
  r.error = openError(path, in);
  if (!r.error.empty()) return r;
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
      r.error = where(path, 1) + "expected 'Acquisition frequency: <f> Hz', got '" +
                printable(l, kQuotedBytes) + "'";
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
      rows.fail("PacketCounter '" + printable(rows.field("PacketCounter"), kQuotedBytes) +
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

}  // namespace pdr_driver
