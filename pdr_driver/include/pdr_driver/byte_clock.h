// A device clock for streams that carry none (WitMotion without its time frame), ROS-free.
#pragma once

#include <cstdint>
#include <vector>

#include "pdr_driver/time_mapper.h"

namespace pdr_driver {

// The module sends the same bytes every period, so a sample's position in the byte stream,
// divided by the bytes per period, counts periods, and keeps counting through corrupt or dropped
// frames (their bytes still arrive). Two things are learned after every reset():
//  1. the bytes per period, as the distance between consecutive samples seen kVotes times;
//  2. the period itself, from the arrival times over learn_span seconds: the slope of the lower
//     convex hull of (periods counted, host receive time), the least-delayed arrivals. A
//     measured rate within kNominalTolerance of the nominal one keeps the nominal period (the
//     mapping behind it estimates the few percent a module's clock is off); otherwise the
//     nearest of the device's rates (within kSnapTolerance), else the measured rate. So a module
//     streaming at 10 Hz read with a nominal 100 Hz is stamped at 10 Hz, not ten times too fast.
// After that the arrivals are measured again every learn_span: a rate more than
// kNominalTolerance from the period in use means the module was set to another rate behind the
// driver's back (its vendor's app, a button); when the next check, which lies wholly after the
// change, says so too, the period is chosen again as above from it, and the count goes on from
// the last sample's device time, so the device time stays continuous (rateChanges()).
// Restart it when the link is reopened (bytes are lost in between) or the driver itself set the
// module's rate.
class ByteClock {
 public:
  static constexpr int kVotes = 8;
  static constexpr int kMinPeriods = 8;  // periods counted before the rate is measured
  static constexpr double kNominalTolerance = 0.2;
  static constexpr double kSnapTolerance = 0.2;

  // nominal_period [s]; device_rates [Hz]: the rates the device can stream at (may be empty);
  // learn_span [s]: host time over which the period is measured.
  ByteClock(double nominal_period, std::vector<double> device_rates, double learn_span = 2.0);

  // Device time [s] of the sample at stream offset `offset` received at host time `host` [s];
  // false while still learning.
  bool deviceTime(uint64_t offset, double host, double& t);
  void reset();

  uint64_t bytesPerPeriod() const { return bytes_per_period_; }
  bool learned() const { return period_ > 0.0; }
  double period() const { return period_; }  // [s] the period used; 0 while learning
  // [Hz] from the arrivals of the latest learn_span (each check's); 0 before the first
  double measuredRate() const { return measured_rate_; }
  double nominalPeriod() const { return nominal_period_; }
  // Times the period was chosen again after a rate change seen in the arrivals (reset() keeps it).
  uint64_t rateChanges() const { return rate_changes_; }

 private:
  struct Arrival {
    double periods, host;
  };
  double choosePeriod(double measured_rate) const;
  // The rate [Hz] of the arrivals, counted at `period` (the lower hull's slope half way through
  // their host time span); false when the hull gives none.
  static bool measureRate(const std::vector<Arrival>& arrivals, double period, double* rate);
  // The arrivals since the last check span learn_span: measure them, choose again on a change.
  void checkRate();

  double nominal_period_;
  std::vector<double> device_rates_;
  double learn_span_;

  bool have_last_ = false;
  uint64_t last_ = 0;
  uint64_t candidate_ = 0;
  int votes_ = 0;
  uint64_t bytes_per_period_ = 0;
  uint64_t origin_ = 0;
  std::vector<Arrival> arrivals_;  // while the period is learned, then since the last check
  double period_ = 0.0;
  double measured_rate_ = 0.0;
  // Device time = base_time_ + (periods - base_periods_) x period_ (re-based at a rate change).
  double base_time_ = 0.0;
  double base_periods_ = 0.0;
  double last_periods_ = 0.0;  // of the previous sample
  bool confirming_ = false;    // the last check saw a rate change: the next one decides
  uint64_t rate_changes_ = 0;
};

// The byte clock and its own mapping to host time: how imu_driver stamps WitMotion samples
// without time frames. The counted periods go through a DeviceTimeMapper whose skew may be up to
// 5 % (a module's clock a little off the period used), estimated only over a long span (a short
// one would tilt with the jitter).
class ByteClockStamper {
 public:
  static TimeMapperConfig mapping();  // max_drift 0.05, min_drift_span 10 s
  ByteClockStamper(double nominal_period, std::vector<double> device_rates);
  // The host time at which the sample at stream offset `offset`, received at `host` [s], was
  // taken; false while the clock learns, or when the sample is not after the previous one.
  // A rate change of the clock restarts the mapping (the relation of the counted periods to the
  // host's time changed where the change went unseen).
  bool stamp(uint64_t offset, double host, double& t);
  void reset();
  const ByteClock& clock() const { return clock_; }
  const DeviceTimeMapper& mapper() const { return mapper_; }

 private:
  ByteClock clock_;
  DeviceTimeMapper mapper_;
  uint64_t rate_changes_ = 0;  // the clock's, when the mapping last restarted for one
  bool have_last_ = false;
  double last_ = 0.0;  // device time of the previous sample stamped
};

}  // namespace pdr_driver
