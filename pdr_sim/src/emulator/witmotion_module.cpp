#include "pdr_sim/emulator/witmotion_module.h"

#include <cstdio>

namespace pdr_sim {
namespace {

// The output rate [Hz] of an RRATE code (WitMotion's protocol); 0 for none. 0x0A (125 Hz) is
// the WT931's only.
double rateOfCode(uint16_t code) {
  static const double kHz[] = {0, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 0, 200};
  return code < sizeof kHz / sizeof kHz[0] ? kHz[code] : 0.0;
}

std::string hex(const char* format, unsigned v) {
  char b[16];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

}  // namespace

WitmotionModule::WitmotionModule(double rate_hz, double source_period)
    : rate_(rate_hz), source_period_(source_period) {}

std::vector<std::string> WitmotionModule::receive(const uint8_t* data, std::size_t size) {
  pending_.insert(pending_.end(), data, data + size);
  std::vector<std::string> reports;
  std::size_t pos = 0, skipped = 0;
  while (pos + 5 <= pending_.size()) {
    if (pending_[pos] != 0xFF || pending_[pos + 1] != 0xAA) {
      ++pos;
      ++skipped;
      continue;
    }
    const uint16_t value = static_cast<uint16_t>(pending_[pos + 3] | (pending_[pos + 4] << 8));
    reports.push_back(apply(pending_[pos + 2], value));
    pos += 5;
  }
  if (skipped > 0) reports.push_back(std::to_string(skipped) + " bytes that start no command");
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(pos));
  return reports;
}

std::string WitmotionModule::apply(uint8_t reg, uint16_t value) {
  const std::string what = "register " + hex("0x%02X", reg) + " = " + hex("0x%04X", value);
  if (reg == 0x69) {
    if (value != 0xB588) return what + ": not the unlock key, ignored";
    unlocked_ = true;
    return "unlock";
  }
  if (!unlocked_) return what + " while locked: ignored";
  if (reg == 0x00) return value == 0 ? "save" : what + ": ignored";
  if (reg != 0x03) return what + ": not emulated, ignored";
  const double hz = rateOfCode(value);
  if (hz <= 0.0) return "RRATE " + hex("0x%02X", value) + ": no such rate code, ignored";
  rate_ = hz;
  have_next_ = false;
  char line[96];
  std::snprintf(
      line, sizeof line, "RRATE 0x%02X: output rate %g Hz%s", value, hz,
      hz * source_period_ > 1.0 + 1e-9 ? " (above the samples' rate: every one sent)" : "");
  return line;
}

bool WitmotionModule::due(double t) {
  if (rate_ * source_period_ >= 1.0 - 1e-9) return true;
  const double period = 1.0 / rate_;
  if (have_next_ && t < next_ - 0.5 * source_period_) return false;
  next_ = have_next_ && t - next_ < period ? next_ + period : t + period;
  have_next_ = true;
  return true;
}

}  // namespace pdr_sim
