// Raw byte logs of the device protocols (readByteLog).
#include <fstream>
#include <variant>

#include "pdr_driver/recording_readers.h"
#include "pdr_driver/text_table.h"

namespace pdr_driver {

ReadResult readByteLog(const std::string& path, StreamParser& parser, double rate) {
  ReadResult r;
  std::ifstream in(path, std::ios::binary);
  r.error = text::openError(path, in);
  if (!r.error.empty()) return r;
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
  std::size_t pressures_before_first = 0, pressures_replaced = 0;
  for (const auto& m : msgs) {
    if (const auto* p = std::get_if<PressureSample>(&m)) {
      // WitMotion 0x56 follows the rate of its period: the stamp of the sample before it, as
      // imu_driver gives it live.
      if (r.samples.empty()) {
        ++pressures_before_first;
        continue;
      }
      PressureSample x = *p;
      x.t = r.samples.back().t;
      if (!r.pressures.empty() && r.pressures.back().t == x.t) {
        // A second one in a period (the sample between them lost): the newer reading is kept.
        r.pressures.back() = x;
        ++pressures_replaced;
      } else {
        r.pressures.push_back(x);
      }
      continue;
    }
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
        r.error = path +
                  ": the samples carry no device time (no 0x50 time frames); give the module's "
                  "output rate to place them";
        r.setting = ReadResult::Setting::kRate;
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
  if (!r.pressures.empty())
    r.notes.push_back(std::to_string(r.pressures.size()) +
                      " pressure readings (stamped as the sample of their period)");
  if (pressures_before_first > 0)
    r.notes.push_back(std::to_string(pressures_before_first) +
                      " pressure frames before the first sample not imported (no period to "
                      "stamp them with)");
  if (pressures_replaced > 0)
    r.notes.push_back(std::to_string(pressures_replaced) +
                      " pressure frames replaced by a newer one in the same period");
  if (r.counters.checksum_errors > 0 || r.counters.bytes_skipped > 0)
    r.notes.push_back(std::to_string(r.counters.checksum_errors) + " checksum errors, " +
                      std::to_string(r.counters.bytes_skipped) + " bytes skipped");
  if (parser.pendingBytes() > 0)
    r.notes.push_back("the log ends inside a frame: its last " +
                      std::to_string(parser.pendingBytes()) + " bytes are not imported");
  r.ok = true;
  return r;
}

}  // namespace pdr_driver
