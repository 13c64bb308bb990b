#include "pdr_sim/emulator/sample_encoder.h"

#include <cmath>
#include <stdexcept>

#include "pdr_driver/device_encoders.h"

namespace pdr_sim {
namespace {

// The emulated module: an MPU-6050-class IMU with a magnetometer, at the encoders' default full
// scales (pdr: +-16 g, +-2000 deg/s, +-4900 uT; WitMotion: its defaults).
pdr_driver::ImuSample toDriverSample(const ImuSample& s, double device_time) {
  pdr_driver::ImuSample d;
  d.t = device_time;
  d.has_device_time = true;
  d.accel = s.accel;
  d.gyro = s.gyro;
  d.has_gyro = true;
  d.mag = s.mag;
  d.has_mag = true;
  return d;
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
  pdr_driver::DeviceInfo info;
  info.protocol_version = 1;
  info.sample_rate = rate_hz_;
  info.serial_number = 1;
  info.model = "pdr_sim";
  info.firmware = "sim-1";
  return pdr_driver::encodePdrDeviceInfo(info, sequence_++, 0);
}

std::vector<uint8_t> SampleEncoder::encode(const ImuSample& s, double device_time,
                                           std::optional<double> pressure) {
  const pdr_driver::ImuSample d = toDriverSample(s, device_time);
  if (pressure && protocol_ != Protocol::kWitmotion) ++pressures_not_sent_;
  switch (protocol_) {
    case Protocol::kWitmotion: {
      std::vector<uint8_t> bytes = pdr_driver::encodeWitmotionSample(d, witmotion_ranges_);
      if (pressure) {
        const auto frame =
            pdr_driver::encodeWitmotionPressure(static_cast<int32_t>(std::lround(*pressure)), 0);
        bytes.insert(bytes.end(), frame.begin(), frame.end());
      }
      return bytes;
    }
    case Protocol::kPdr: {
      // The device clock in microseconds wraps at 2^32, as on the wire.
      const auto micros = static_cast<uint32_t>(
          static_cast<uint64_t>(std::llround(device_time * 1e6)) & 0xFFFFFFFFull);
      return pdr_driver::encodePdrSample(d, sequence_++, micros);
    }
    case Protocol::kCsv: {
      const std::string line = pdr_driver::encodeCsvSampleLine(d);
      return std::vector<uint8_t>(line.begin(), line.end());
    }
  }
  return {};
}

}  // namespace pdr_sim
