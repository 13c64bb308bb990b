// Xsens MT Manager text exports (readXsensText).
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "pdr_driver/printable_text.h"
#include "pdr_driver/recording_readers.h"
#include "pdr_driver/text_table.h"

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
  TableFormat format;
  format.separator = TableFormat::Separator::kWhiteSpace;
  format.header_on_first_line = true;  // line 2, under the rate
  format.case_sensitive = true;
  TextTable rows(in, path, format, r.lines);
  if (!rows.readHeader(where(path, 2) + "missing the column header") ||
      !rows.require({"PacketCounter", "Acc_X", "Acc_Y", "Acc_Z", "Gyr_X", "Gyr_Y", "Gyr_Z"})) {
    r.lines = rows.lines();
    r.error = rows.error();
    return r;
  }
  r.has_gyro = true;
  const bool mag_cols = rows.has("Mag_X") && rows.has("Mag_Y") && rows.has("Mag_Z");
  r.has_mag = mag_cols && o.mag_field_tesla > 0.0;
  if (mag_cols && !r.has_mag)
    r.notes.push_back(
        "normalised Mag_X/Y/Z not imported (give the local field strength to scale "
        "them to tesla)");
  bool started = false;
  uint64_t last_unwrapped = 0;
  uint32_t last_raw = 0;
  while (rows.next()) {
    double counter;
    if (!rows.number("PacketCounter", counter)) break;
    if (counter < 0 || counter > 65535 || counter != std::floor(counter)) {
      rows.fail("PacketCounter '" + printable(rows.cell("PacketCounter"), kQuotedBytes) +
                "' is not an integer in 0..65535");
      break;
    }
    const auto raw = static_cast<uint32_t>(counter);
    uint64_t unwrapped = raw;
    if (started) {
      const uint32_t step = (raw - last_raw) & 0xFFFFu;
      if (step == 0 || step > 0x8000u) {
        rows.fail("PacketCounter " + std::to_string(raw) + " does not advance (previous " +
                  std::to_string(last_raw) + ")");
        break;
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
    if (!rows.numbers("Acc_X", "Acc_Y", "Acc_Z", s.accel.data())) break;
    if (!rows.numbers("Gyr_X", "Gyr_Y", "Gyr_Z", s.gyro.data())) break;
    s.has_gyro = true;
    if (r.has_mag) {
      if (!rows.numbers("Mag_X", "Mag_Y", "Mag_Z", s.mag.data())) break;
      s.has_mag = true;
      s.mag *= o.mag_field_tesla;
    }
    r.samples.push_back(s);
  }
  r.lines = rows.lines();
  r.blank_lines = rows.blankLines();
  r.error = rows.error();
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
