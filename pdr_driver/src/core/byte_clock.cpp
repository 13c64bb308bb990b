#include "pdr_driver/byte_clock.h"

#include <cmath>
#include <utility>

#include "pdr_driver/lower_hull.h"

namespace pdr_driver {

ByteClock::ByteClock(double nominal_period, std::vector<double> device_rates, double learn_span)
    : nominal_period_(nominal_period),
      device_rates_(std::move(device_rates)),
      learn_span_(learn_span) {}

void ByteClock::reset() {
  have_last_ = false;
  votes_ = 0;
  bytes_per_period_ = 0;
  arrivals_.clear();
  period_ = 0.0;
  measured_rate_ = 0.0;
  base_time_ = 0.0;
  base_periods_ = 0.0;
  last_periods_ = 0.0;
  confirming_ = false;
}

bool ByteClock::measureRate(const std::vector<Arrival>& arrivals, double period, double* rate) {
  // The hull of (periods x period, host - that): its slope s says the true period is
  // period x (1 + s). The edge is taken where the host time is half way through, so that a
  // backlog delivered at once (many periods at one host time) does not decide it.
  const Arrival& first = arrivals.front();
  const double mid_host = first.host + 0.5 * (arrivals.back().host - first.host);
  LowerHull hull;
  double x_mid = 0.0;
  bool have_mid = false;
  for (const Arrival& a : arrivals) {
    const double x = (a.periods - first.periods) * period;
    hull.add(x, a.host - x);
    if (!have_mid && a.host >= mid_host) {
      x_mid = x;
      have_mid = true;
    }
  }
  double slope = 0.0;
  if (!hull.slopeAt(x_mid, slope) || !(slope > -1.0)) return false;
  *rate = 1.0 / (period * (1.0 + slope));
  return true;
}

void ByteClock::checkRate() {
  double rate = 0.0;
  const bool measured = measureRate(arrivals_, period_, &rate);
  arrivals_.clear();
  if (!measured) return;
  measured_rate_ = rate;
  const bool changed = std::abs(rate * period_ - 1.0) > kNominalTolerance;
  // A change seen in one check is taken from the next, which lies wholly after it (a check that
  // straddles a speed-up measures a rate between the two).
  const bool take = changed && confirming_;
  confirming_ = changed && !confirming_;
  if (!take) return;
  const double period = choosePeriod(rate);
  if (period == period_) return;
  // From this sample on at the new period; the previous sample's device time stays.
  base_time_ += (last_periods_ - base_periods_) * period_;
  base_periods_ = last_periods_;
  period_ = period;
  ++rate_changes_;
}

double ByteClock::choosePeriod(double measured_rate) const {
  if (std::abs(measured_rate * nominal_period_ - 1.0) <= kNominalTolerance) return nominal_period_;
  double best = 0.0;
  for (double r : device_rates_) {
    if (best == 0.0 ||
        std::abs(std::log(r / measured_rate)) < std::abs(std::log(best / measured_rate)))
      best = r;
  }
  if (best > 0.0 && std::abs(best / measured_rate - 1.0) <= kSnapTolerance) return 1.0 / best;
  return 1.0 / measured_rate;
}

bool ByteClock::deviceTime(uint64_t offset, double host, double& t) {
  if (bytes_per_period_ == 0) {
    if (have_last_ && offset > last_) {
      const uint64_t d = offset - last_;
      if (d == candidate_) {
        if (++votes_ >= kVotes) {
          bytes_per_period_ = d;
          origin_ = offset;
        }
      } else if (votes_ <= 1) {
        candidate_ = d;
        votes_ = 1;
      } else {
        --votes_;  // a distance across a dropped sample: the candidate stays, weakened
      }
    }
    have_last_ = true;
    last_ = offset;
    if (bytes_per_period_ == 0) return false;
  }
  // Offsets before the origin cannot come (the stream only advances), but be safe.
  const double periods =
      std::round(offset >= origin_ ? static_cast<double>(offset - origin_) / bytes_per_period_
                                   : -static_cast<double>(origin_ - offset) / bytes_per_period_);
  arrivals_.push_back({periods, host});
  const Arrival& first = arrivals_.front();
  const bool span = host - first.host >= learn_span_ && periods - first.periods >= kMinPeriods;
  if (period_ == 0.0) {
    if (!span) return false;
    double rate = 0.0;
    const bool ok = measureRate(arrivals_, nominal_period_, &rate);
    arrivals_.clear();
    if (!ok) return false;  // measure again
    measured_rate_ = rate;
    period_ = choosePeriod(rate);
    base_time_ = 0.0;
    base_periods_ = 0.0;
  } else if (span) {
    checkRate();
  }
  last_periods_ = periods;
  t = base_time_ + (periods - base_periods_) * period_;
  return true;
}

TimeMapperConfig ByteClockStamper::mapping() {
  TimeMapperConfig c;
  c.max_drift = 0.05;
  c.min_drift_span = 10.0;
  return c;
}

ByteClockStamper::ByteClockStamper(double nominal_period, std::vector<double> device_rates)
    : clock_(nominal_period, std::move(device_rates)), mapper_(mapping()) {}

void ByteClockStamper::reset() {
  clock_.reset();
  mapper_.reset();
  have_last_ = false;
}

bool ByteClockStamper::stamp(uint64_t offset, double host, double& t) {
  double device = 0.0;
  if (!clock_.deviceTime(offset, host, device) || (have_last_ && device <= last_)) return false;
  if (clock_.rateChanges() != rate_changes_) {
    rate_changes_ = clock_.rateChanges();
    mapper_.reset();
  }
  have_last_ = true;
  last_ = device;
  t = mapper_.map(device, host);
  return true;
}

}  // namespace pdr_driver
