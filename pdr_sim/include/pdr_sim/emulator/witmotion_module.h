// How an emulated WitMotion module takes the commands the driver writes to it, after WitMotion's
// published protocol: a register write is FF AA <register> <value low> <value high>; every write
// but the unlock (register 0x69, value 0xB588) is ignored while the module is locked; RRATE
// (register 0x03) sets the output rate; save (register 0x00, value 0) would keep the settings
// in flash (reported only). The unlock is not modelled to expire. Bytes that start no command
// are skipped. ROS-free.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pdr_sim {

class WitmotionModule {
 public:
  // rate_hz: the output rate the module starts at; source_period [s]: the samples' spacing.
  WitmotionModule(double rate_hz, double source_period);
  // Takes the bytes written to the module; one report line per command ("unlock", "RRATE 0x09:
  // output rate 100 Hz", "... while locked: ignored").
  std::vector<std::string> receive(const uint8_t* data, std::size_t size);
  double rate() const { return rate_; }
  bool unlocked() const { return unlocked_; }
  // Whether the sample at stream time t [s] goes out at the current rate: every one when the
  // rate is at or above the source's, else one per 1 / rate.
  bool due(double t);

 private:
  std::string apply(uint8_t reg, uint16_t value);
  double rate_;
  double source_period_;
  bool unlocked_ = false;
  bool have_next_ = false;
  double next_ = 0.0;  // stream time of the next sample to send (rate below the source's)
  std::vector<uint8_t> pending_;
};

}  // namespace pdr_sim
