#include "pdr_driver/sequence_tracker.h"

namespace pdr_driver {

SequenceTracker::SequenceTracker(unsigned bits) : modulus_(uint64_t{1} << bits) {}

uint32_t SequenceTracker::update(uint32_t counter) {
  counter = static_cast<uint32_t>(counter % modulus_);
  if (!started_) {
    started_ = true;
    last_ = counter;
    unwrapped_ = counter;
    return 0;
  }
  const uint64_t step = (counter + modulus_ - last_) % modulus_;
  last_ = counter;
  // A step of 0 (repeat) or more than half the range (a counter that went backwards, e.g. the
  // module rebooted) is not a gap: restart from here.
  if (step == 0 || step > modulus_ / 2) {
    unwrapped_ = counter;
    return 0;
  }
  unwrapped_ += step;
  return static_cast<uint32_t>(step - 1);
}

}  // namespace pdr_driver
