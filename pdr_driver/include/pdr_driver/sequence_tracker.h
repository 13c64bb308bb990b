// Detects dropped frames from a wrapping frame counter.
#pragma once

#include <cstdint>

namespace pdr_driver {

class SequenceTracker {
 public:
  // bits: width of the counter (it wraps from 2^bits - 1 to 0).
  explicit SequenceTracker(unsigned bits = 16);
  // Returns the number of frames missing between the previous counter value and this one
  // (0 for consecutive values, also for the first value). A repeated or backward value (a module
  // reset) returns 0 and restarts the tracking.
  uint32_t update(uint32_t counter);
  // Counter extended over wrap-arounds (monotonic while the stream is consecutive).
  uint64_t unwrapped() const { return unwrapped_; }
  void reset() { started_ = false; }

 private:
  uint64_t modulus_;
  bool started_ = false;
  uint32_t last_ = 0;
  uint64_t unwrapped_ = 0;
};

}  // namespace pdr_driver
