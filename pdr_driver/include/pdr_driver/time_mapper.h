// Device-to-host time mapping. A module's clock (timestamp or counter x period) runs at a slightly
// different rate than the host's, and Bluetooth delivers frames late by a variable delay (tens of
// ms, in bursts) but never early. The mapper fits host = offset + skew * device on the lower
// convex hull of the (device, host-receive) pairs over a sliding window (minimum-delay estimate:
// the least-delayed frames tell the true relation), so the output follows the device clock's
// spacing and absorbs the jitter. The output never goes backwards and never lies after the receive
// time.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "pdr_driver/lower_hull.h"

namespace pdr_driver {

struct TimeMapperConfig {
  double window = 20.0;          // [s] device time kept for the fit
  double min_drift_span = 4.0;   // [s] span needed before the skew is estimated (else skew = 1)
  double max_drift = 2e-3;       // [-] |skew - 1| limit (2000 ppm); crystals are within 100 ppm
  double reset_threshold = 1.0;  // [s] a frame received this much before its mapped time
                                 // (impossible unless the device clock jumped) restarts the mapping
  double max_latency = 10.0;     // [s] a frame received this much after its mapped time restarts
                                 // it too; below that, late frames are a delivered backlog whose
                                 // device times stay right
};

class DeviceTimeMapper {
 public:
  explicit DeviceTimeMapper(const TimeMapperConfig& config = {});
  // device_t: device time [s] (unwrapped); host_t: host receive time [s]. Returns the host time
  // at which the sample was taken.
  double map(double device_t, double host_t);
  void reset();
  // The current mapping of a device time without updating the fit (events stamped by the device
  // clock between samples, e.g. on-board steps). Before the first map() it returns device_t.
  double convert(double device_t) const { return started_ ? offset_ + skew_ * device_t : device_t; }
  double skew() const { return skew_; }      // host seconds per device second
  double offset() const { return offset_; }  // [s]
  uint64_t resets() const { return resets_; }

 private:
  void refit();
  struct Pair {
    double device, host;
  };
  TimeMapperConfig config_;
  std::deque<Pair> pairs_;
  LowerHull hull_;  // scratch for refit()
  double skew_ = 1.0;
  double offset_ = 0.0;
  bool started_ = false;
  double last_device_ = 0.0;
  double last_out_ = 0.0;
  bool have_out_ = false;
  uint64_t resets_ = 0;
  unsigned since_fit_ = 0;
};

// Stamps for samples that carry no device time (WitMotion without its time frame): a burst of
// `count` samples read at once at host time `host_t` is spread back at the nominal period, and
// the result is kept strictly increasing.
class BurstStamper {
 public:
  explicit BurstStamper(double period) : period_(period) {}
  double stamp(double host_t, std::size_t index, std::size_t count);
  void reset() { have_last_ = false; }

 private:
  double period_;
  bool have_last_ = false;
  double last_ = 0.0;
};

}  // namespace pdr_driver
