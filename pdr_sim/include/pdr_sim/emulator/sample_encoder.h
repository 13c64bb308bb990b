// The byte stream a module would send for simulated samples, in one of the driver's protocols
// (the encoders are pdr_driver's own: WitMotion frames, the pdr C header, CSV text). ROS-free.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pdr_driver/witmotion.h"
#include "pdr_sim/imu_simulator.h"

namespace pdr_sim {

enum class Protocol { kWitmotion, kPdr, kCsv };

// "witmotion" | "pdr" | "csv"; throws std::invalid_argument naming the value otherwise.
Protocol parseProtocol(const std::string& name);

class SampleEncoder {
 public:
  explicit SampleEncoder(Protocol protocol, double rate_hz = 100.0);

  // What a module sends when a link comes up (pdr: DEVICE_INFO; others: nothing).
  std::vector<uint8_t> greeting();
  // One sample period; `device_time` [s] is the module's own clock. With `pressure` [Pa] the
  // period also carries the barometer's reading: WitMotion sends it as a 0x56 frame after the
  // sample's (whole pascals, altitude field 0: the driver uses the pressure only); the pdr and
  // CSV protocols have no pressure field, so it is not sent (counted, pressuresNotSent()).
  std::vector<uint8_t> encode(const ImuSample& sample, double device_time,
                              std::optional<double> pressure = std::nullopt);
  std::uint64_t pressuresNotSent() const { return pressures_not_sent_; }

  Protocol protocol() const { return protocol_; }

 private:
  Protocol protocol_;
  double rate_hz_;
  pdr_driver::WitmotionRanges witmotion_ranges_;
  uint16_t sequence_ = 0;  // pdr frame counter, wraps at 65536 as on the wire
  std::uint64_t pressures_not_sent_ = 0;
};

}  // namespace pdr_sim
