#include "pdr_driver/device_encoders.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "pdr_driver/pdr_protocol_encode.h"

namespace pdr_driver {
namespace {

int16_t raw(double value, double full_scale) {
  const double r = std::round(value / full_scale * 32768.0);
  return static_cast<int16_t>(std::clamp(r, -32768.0, 32767.0));
}

std::vector<uint8_t> bytes(const uint8_t* b, std::size_t n) { return {b, b + n}; }

}  // namespace

std::vector<uint8_t> encodePdrSample(const ImuSample& s, uint16_t seq, uint32_t ts,
                                     const PdrEncodeRanges& r) {
  pdr_raw_sample_t f;
  std::memset(&f, 0, sizeof f);
  f.flags = static_cast<uint8_t>((s.has_gyro ? PDR_FLAG_GYRO : 0) | (s.has_mag ? PDR_FLAG_MAG : 0) |
                                 (s.has_temperature ? PDR_FLAG_TEMPERATURE : 0));
  f.accel_fs_g = r.accel_fs_g;
  f.gyro_fs_dps = r.gyro_fs_dps;
  f.mag_fs_ut = r.mag_fs_ut;
  for (int i = 0; i < 3; ++i) {
    f.accel[i] = raw(s.accel[i], r.accel_fs_g * 9.80665);
    if (s.has_gyro) f.gyro[i] = raw(s.gyro[i], r.gyro_fs_dps * M_PI / 180.0);
    if (s.has_mag) f.mag[i] = raw(s.mag[i], r.mag_fs_ut * 1e-6);
  }
  if (s.has_temperature)
    f.temperature_centi =
        static_cast<int16_t>(std::clamp(std::round(s.temperature * 100.0), -32768.0, 32767.0));
  uint8_t buf[PDR_MAX_FRAME_SIZE];
  return bytes(buf, pdr_encode_raw_sample(buf, sizeof buf, seq, ts, &f));
}

std::vector<uint8_t> encodePdrStep(const OnboardStep& e, uint16_t seq, uint32_t ts) {
  pdr_step_event_t f;
  f.index = e.index;
  f.length_mm = static_cast<uint16_t>(std::clamp(std::round(e.length * 1000.0), 0.0, 65535.0));
  const double h = std::remainder(e.heading, 2.0 * M_PI);  // [-pi, pi]
  f.heading_e4 = static_cast<int16_t>(std::clamp(std::round(h * 1e4), -31416.0, 31416.0));
  f.period_ms = static_cast<uint16_t>(std::clamp(std::round(e.period * 1000.0), 0.0, 65535.0));
  uint8_t buf[PDR_MAX_FRAME_SIZE];
  return bytes(buf, pdr_encode_step_event(buf, sizeof buf, seq, ts, &f));
}

std::vector<uint8_t> encodePdrDeviceInfo(const DeviceInfo& d, uint16_t seq, uint32_t ts) {
  pdr_device_info_t f;
  std::memset(&f, 0, sizeof f);
  f.protocol_version = d.protocol_version ? d.protocol_version : PDR_PROTOCOL_VERSION;
  f.rate_centihz =
      static_cast<uint16_t>(std::clamp(std::round(d.sample_rate * 100.0), 0.0, 65535.0));
  f.serial_number = d.serial_number;
  std::memcpy(f.model, d.model.data(), std::min<std::size_t>(16, d.model.size()));
  std::memcpy(f.firmware, d.firmware.data(), std::min<std::size_t>(16, d.firmware.size()));
  uint8_t buf[PDR_MAX_FRAME_SIZE];
  return bytes(buf, pdr_encode_device_info(buf, sizeof buf, seq, ts, &f));
}

std::string encodeCsvSampleLine(const ImuSample& s) {
  char line[256];
  const int n =
      std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.6f,%.7f,%.7f,%.7f", s.t, s.accel.x(),
                    s.accel.y(), s.accel.z(), s.gyro.x(), s.gyro.y(), s.gyro.z());
  if (s.has_mag && n > 0 && n < static_cast<int>(sizeof line))
    std::snprintf(line + n, sizeof line - n, ",%.4f,%.4f,%.4f", s.mag.x() * 1e6, s.mag.y() * 1e6,
                  s.mag.z() * 1e6);
  return std::string(line) + "\n";
}

}  // namespace pdr_driver
