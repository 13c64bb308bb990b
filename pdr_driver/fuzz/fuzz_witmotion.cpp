// libFuzzer harness: arbitrary bytes, split at an arbitrary point, into the WitMotion parser.
// Invariants: no crash, every byte accounted for, every sample within the full-scale ranges.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "pdr_driver/witmotion.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  pdr_driver::WitmotionParser p;
  std::vector<pdr_driver::Message> out;
  const size_t split = data[0] % size;
  p.feed(data, split, out);
  p.feed(data + split, size - split, out);
  if (p.counters().bytes != size) std::abort();
  const double amax = 16 * pdr_driver::kStandardGravity * 1.0001, wmax = 2000 * M_PI / 180 * 1.0001;
  for (const auto& m : out) {
    if (const auto* s = std::get_if<pdr_driver::ImuSample>(&m)) {
      if (s->accel.cwiseAbs().maxCoeff() > amax || s->gyro.cwiseAbs().maxCoeff() > wmax)
        std::abort();
    }
  }
  if (p.counters().samples > p.counters().frames) std::abort();
  return 0;
}
