#include "pdr_sim/emulator/sample_encoder.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "pdr_driver/pdr_protocol_encode.h"

namespace pdr_sim {
namespace {

// The pdr frames' full-scale ranges of the emulated module (an MPU-6050 at +-16 g,
// +-2000 deg/s and a magnetometer at +-4900 uT, as the common breakout boards).
constexpr uint8_t kAccelFsG = 16;
constexpr uint16_t kGyroFsDps = 2000;
constexpr uint16_t kMagFsUt = 4900;

int16_t toRaw(double value, double full_scale) {
  const double raw = std::round(value / full_scale * 32768.0);
  return static_cast<int16_t>(std::clamp(raw, -32768.0, 32767.0));
}

}  // namespace

Protocol parseProtocol(const std::string& name) {
  if (name == "witmotion") return Protocol::kWitmotion;
  if (name == "pdr") return Protocol::kPdr;
  if (name == "csv") return Protocol::kCsv;
  throw std::invalid_argument("protocol '" + name + "' is not one of: witmotion, pdr, csv");
}

SampleEncoder::SampleEncoder(Protocol protocol, double rate_hz)
    : protocol_(protocol), rate_hz_(rate_hz) {}

std::vector<uint8_t> SampleEncoder::greeting() {
  if (protocol_ != Protocol::kPdr) return {};
  pdr_device_info_t info{};
  info.protocol_version = PDR_PROTOCOL_VERSION;
  info.rate_centihz = static_cast<uint16_t>(std::lround(rate_hz_ * 100.0));
  info.serial_number = 1;
  std::memcpy(info.model, "pdr_sim", 7);  // NUL-padded fields (zero-initialised above)
  std::memcpy(info.firmware, "sim-1", 5);
  std::vector<uint8_t> out(PDR_MAX_FRAME_SIZE);
  out.resize(pdr_encode_device_info(out.data(), out.size(), sequence_++, 0, &info));
  return out;
}

std::vector<uint8_t> SampleEncoder::encode(const ImuSample& s, double device_time) {
  switch (protocol_) {
    case Protocol::kWitmotion: {
      pdr_driver::ImuSample w;
      w.accel = s.accel;
      w.gyro = s.gyro;
      w.has_gyro = true;
      w.mag = s.mag;
      w.has_mag = true;
      return pdr_driver::encodeWitmotionSample(w, witmotion_ranges_);
    }
    case Protocol::kPdr: {
      pdr_raw_sample_t raw{};
      raw.flags = PDR_FLAG_GYRO | PDR_FLAG_MAG;
      raw.accel_fs_g = kAccelFsG;
      raw.gyro_fs_dps = kGyroFsDps;
      raw.mag_fs_ut = kMagFsUt;
      for (int i = 0; i < 3; ++i) {
        raw.accel[i] = toRaw(s.accel[i], kAccelFsG * 9.80665);
        raw.gyro[i] = toRaw(s.gyro[i], kGyroFsDps * M_PI / 180.0);
        raw.mag[i] = toRaw(s.mag[i], kMagFsUt * 1e-6);
      }
      const auto micros = static_cast<uint32_t>(
          static_cast<uint64_t>(std::llround(device_time * 1e6)) & 0xFFFFFFFFull);
      std::vector<uint8_t> out(PDR_MAX_FRAME_SIZE);
      out.resize(pdr_encode_raw_sample(out.data(), out.size(), sequence_++, micros, &raw));
      return out;
    }
    case Protocol::kCsv: {
      char line[256];
      const int n =
          std::snprintf(line, sizeof line, "%.4f,%.5f,%.5f,%.5f,%.6f,%.6f,%.6f,%.4g,%.4g,%.4g\n",
                        device_time, s.accel.x(), s.accel.y(), s.accel.z(), s.gyro.x(), s.gyro.y(),
                        s.gyro.z(), s.mag.x(), s.mag.y(), s.mag.z());
      return std::vector<uint8_t>(line, line + n);
    }
  }
  return {};
}

}  // namespace pdr_sim
