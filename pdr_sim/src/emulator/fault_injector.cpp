#include "pdr_sim/emulator/fault_injector.h"

#include <cmath>
#include <sstream>

namespace pdr_sim {

std::string FaultConfig::validate() const {
  auto bad = [](const char* field, double v, const char* range) {
    std::ostringstream os;
    os << field << " = " << v << " is out of range (" << range << ")";
    return os.str();
  };
  if (!(corrupt_fraction >= 0.0 && corrupt_fraction <= 1.0)) {
    return bad("corrupt", corrupt_fraction, "0-1");
  }
  if (!(drop_fraction >= 0.0 && drop_fraction <= 1.0)) return bad("drop", drop_fraction, "0-1");
  if (!(cut_for >= 0.0)) return bad("cut-for", cut_for, ">= 0 s");
  if (!(jitter >= 0.0 && jitter < 1.0)) return bad("jitter", jitter, "0-1 s");
  return "";
}

FaultInjector::FaultInjector(const FaultConfig& config, std::uint64_t seed)
    : config_(config), rng_(seed) {}

bool FaultInjector::apply(std::vector<uint8_t>& bytes) {
  if (config_.drop_fraction > 0.0 && uniform_(rng_) < config_.drop_fraction) {
    ++counters_.frames_dropped;
    return false;
  }
  bool corrupted = false;
  if (config_.corrupt_fraction > 0.0) {
    for (uint8_t& b : bytes) {
      if (uniform_(rng_) < config_.corrupt_fraction) {
        // A different value: xor with a non-zero byte.
        b ^= static_cast<uint8_t>(1 + static_cast<int>(uniform_(rng_) * 255.0) % 255);
        ++counters_.bytes_corrupted;
        corrupted = true;
      }
    }
  }
  counters_.frames_corrupted += corrupted ? 1 : 0;
  ++counters_.frames_sent;
  counters_.bytes_sent += bytes.size();
  return true;
}

double FaultInjector::nextDelay() {
  return config_.jitter > 0.0 ? std::abs(config_.jitter * normal_(rng_)) : 0.0;
}

bool FaultInjector::linkDown(double t) const {
  return config_.cut_at >= 0.0 && t >= config_.cut_at && t < config_.cut_at + config_.cut_for;
}

}  // namespace pdr_sim
