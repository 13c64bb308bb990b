// Faults of a real Bluetooth serial link, injected into an emulated byte stream: corrupted
// bytes, dropped frames, a cut link and send-time jitter. ROS-free; seeded, so repeatable.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace pdr_sim {

struct FaultConfig {
  double corrupt_fraction = 0.0;  // fraction of bytes replaced by a random other value, 0-1
  double drop_fraction = 0.0;     // fraction of sample periods not sent at all, 0-1
  double cut_at = -1.0;           // [s] stream time at which the link goes down; < 0 = never
  double cut_for = 0.0;           // [s] how long it stays down
  double jitter = 0.0;            // [s] sd of the extra delay of each write (>= 0)

  // "" when valid, else a message naming the field, its value and the range.
  std::string validate() const;
};

struct FaultCounters {
  uint64_t frames_sent = 0;
  uint64_t frames_dropped = 0;
  uint64_t bytes_sent = 0;
  uint64_t bytes_corrupted = 0;
  uint64_t frames_corrupted = 0;  // sample periods with at least one corrupted byte
};

class FaultInjector {
 public:
  FaultInjector(const FaultConfig& config, std::uint64_t seed);

  // Decides the fate of one sample period: false = drop it. Otherwise corrupts `bytes` in place.
  bool apply(std::vector<uint8_t>& bytes);
  // The extra delay [s] of the next write (>= 0).
  double nextDelay();
  // Whether stream time t [s] falls inside the link cut.
  bool linkDown(double t) const;

  const FaultCounters& counters() const { return counters_; }

 private:
  FaultConfig config_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::normal_distribution<double> normal_{0.0, 1.0};
  FaultCounters counters_;
};

}  // namespace pdr_sim
