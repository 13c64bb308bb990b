#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <variant>

#include "pdr_driver/byte_clock.h"
#include "pdr_driver/time_mapper.h"
#include "pdr_driver/witmotion.h"
#include "pdr_driver/witmotion_commands.h"

using namespace pdr_driver;

namespace {

// A WitMotion module's bytes for one period (acceleration, rate, field: 33 bytes), the sample's
// index written into the acceleration's x so that a test can tell which sample it got.
std::vector<uint8_t> periodBytes(int index) {
  std::vector<uint8_t> b;
  for (const auto& f :
       {encodeWitmotionFrame(0x51, static_cast<int16_t>(index % 30000), 0, 2048, 0),
        encodeWitmotionFrame(0x52, 0, 0, 0, 0), encodeWitmotionFrame(0x54, 1, 2, 3, 0)})
    b.insert(b.end(), f.begin(), f.end());
  return b;
}

int sampleIndex(const ImuSample& s) {
  return static_cast<int>(std::lround(s.accel.x() / (16 * 9.80665 / 32768)));
}

struct Arrival {
  uint64_t offset;
  double host;
};

// A module streaming at `rate` Hz for `seconds`, 33 bytes per period, delivered 2 ms + 0-40 ms
// late; the first `backlog` seconds arrive at once when the link opens (bytes buffered while it
// connected).
std::vector<Arrival> arrivals(double rate, double seconds, double backlog, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(0.0, 0.040);
  std::vector<Arrival> out;
  const double open = 50.0 + backlog;
  double last = 0.0;
  for (int i = 0; i < static_cast<int>(rate * seconds); ++i) {
    const double sampled = 50.0 + i / rate;
    double host = sampled < open ? open : sampled + 0.002 + jitter(rng);
    host = std::max(host, last);  // a stream delivers in order
    last = host;
    out.push_back({1000 + 33ull * i, host});
  }
  return out;
}

// Feeds the arrivals; returns the device time of every sample stamped, by index (NaN before).
std::vector<double> run(ByteClock& c, const std::vector<Arrival>& in) {
  std::vector<double> t(in.size(), std::nan(""));
  for (std::size_t i = 0; i < in.size(); ++i) {
    double d;
    if (c.deviceTime(in[i].offset, in[i].host, d)) t[i] = d;
  }
  return t;
}

}  // namespace

TEST(ByteClock, LearnsBytesPerPeriodAndCountsThroughDrops) {
  ByteClock c(0.005, witmotionStreamRates());
  double t = -1;
  uint64_t off = 1000;
  int learned_at = -1;
  int i = 0;
  for (; i < 1000; ++i, off += 33) {
    if (i == 3) continue;  // a dropped sample before learning: weakens, does not confuse
    if (c.deviceTime(off, 10.0 + i * 0.005, t) && learned_at < 0) learned_at = i;
  }
  EXPECT_EQ(c.bytesPerPeriod(), 33u);
  ASSERT_GE(learned_at, 0);
  EXPECT_DOUBLE_EQ(c.period(), 0.005);
  ASSERT_TRUE(c.deviceTime(off + 5 * 33, 10.0 + (i + 5) * 0.005, t));  // 5 periods dropped
  double t0;
  ASSERT_TRUE(c.deviceTime(1000 + learned_at * 33, 10.0 + (i + 6) * 0.005, t0));
  EXPECT_NEAR(t - t0, (i + 5 - learned_at) * 0.005, 1e-12);
}

// A factory 10 Hz module read with the default ~expected_rate of 100 Hz: the byte clock
// measures the arrivals and counts at the module's 10 Hz (a WitMotion rate), with 0-40 ms
// jitter and a second of backlog delivered at once when the link opened. With the nominal period
// the samples would be stamped 0.01 s apart, ten times too fast.
TEST(ByteClock, LearnsTheModulesRateFarFromTheNominalOne) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    ByteClock c(1.0 / 100.0, witmotionStreamRates());
    const auto in = arrivals(10.0, 20.0, 1.0, seed);
    const auto t = run(c, in);
    ASSERT_TRUE(c.learned()) << seed;
    EXPECT_DOUBLE_EQ(c.period(), 0.1) << seed;
    EXPECT_NEAR(c.measuredRate(), 10.0, 0.3) << seed;
    int stamped = 0;
    for (std::size_t i = 1; i < t.size(); ++i) {
      if (std::isnan(t[i - 1])) continue;
      EXPECT_NEAR(t[i] - t[i - 1], 0.1, 1e-9);
      ++stamped;
    }
    EXPECT_GT(stamped, 150) << seed;  // learnt within 5 s of the 20
  }
}

// Close to the nominal rate the nominal period stays (the mapping estimates the rest); far from
// it and from every device rate, the measured rate is used; the backlog at the connection may
// hold more periods than the live arrivals of the learning span.
TEST(ByteClock, NominalKeptWhenCloseMeasuredWhenNoDeviceRateFits) {
  ByteClock close(1.0 / 200.0, witmotionStreamRates());
  run(close, arrivals(199.4, 10.0, 0.5, 7));
  ASSERT_TRUE(close.learned());
  EXPECT_DOUBLE_EQ(close.period(), 1.0 / 200.0);
  EXPECT_NEAR(close.measuredRate(), 199.4, 199.4 * 0.01);

  ByteClock odd(1.0 / 100.0, witmotionStreamRates());  // 37 Hz: no WitMotion rate
  run(odd, arrivals(37.0, 10.0, 0.5, 8));
  ASSERT_TRUE(odd.learned());
  EXPECT_NEAR(1.0 / odd.period(), 37.0, 37.0 * 0.01);

  // 4 s buffered: learnt from the first 2 s of live arrivals (with the edge at the mean
  // period the backlog would decide the slope, and the clock would measure again).
  ByteClock backlog(1.0 / 100.0, witmotionStreamRates());
  const auto in = arrivals(20.0, 20.0, 4.0, 9);
  const auto t = run(backlog, in);
  ASSERT_TRUE(backlog.learned());
  EXPECT_DOUBLE_EQ(backlog.period(), 1.0 / 20.0);
  std::size_t first = 0;
  while (first < t.size() && std::isnan(t[first])) ++first;
  ASSERT_LT(first, t.size());
  EXPECT_LT(in[first].host - in.front().host, 2.2);
}

// After reset() (a reconnection, or the module told another rate) the clock learns again.
TEST(ByteClock, ResetLearnsAgain) {
  ByteClock c(1.0 / 100.0, witmotionStreamRates());
  run(c, arrivals(100.0, 5.0, 0.0, 2));
  ASSERT_TRUE(c.learned());
  EXPECT_DOUBLE_EQ(c.period(), 0.01);
  c.reset();
  EXPECT_FALSE(c.learned());
  EXPECT_EQ(c.bytesPerPeriod(), 0u);
  run(c, arrivals(5.0, 20.0, 0.0, 3));
  ASSERT_TRUE(c.learned());
  EXPECT_DOUBLE_EQ(c.period(), 0.2);
}

// WitMotion has no counter: at 200 Hz with 1% corrupted bytes (a fifth of the samples lost) and
// 0-40 ms Bluetooth jitter, the byte clock plus mapping (ByteClockStamper, as imu_driver) stamps
// every published sample within a few ms of its true sampling instant, although the nominal rate is
// 0.3% off; and a 10 Hz module read at a nominal 100 Hz, the same way.
TEST(ByteClock, WitmotionStampsThroughCorruptionAndJitter) {
  struct Case {
    double true_rate, nominal_rate, seconds;
  };
  for (const Case& k : {Case{199.4, 200.0, 60.0}, Case{10.0, 100.0, 120.0}}) {
    std::mt19937 rng(3);
    std::bernoulli_distribution corrupt(0.01);
    std::uniform_int_distribution<int> delta(1, 255);
    std::uniform_real_distribution<double> jitter(0.0, 0.040);
    const double true_period = 1.0 / k.true_rate;
    WitmotionParser parser;
    ByteClockStamper stamper(1.0 / k.nominal_rate, witmotionStreamRates());  // as imu_driver
    double worst = 0.0, last = -1.0;
    int stamped = 0;
    const int n = static_cast<int>(k.true_rate * k.seconds);
    for (int i = 0; i < n; ++i) {
      std::vector<uint8_t> b = periodBytes(i);
      for (auto& x : b)
        if (corrupt(rng)) x = static_cast<uint8_t>(x + delta(rng));
      const double sampled = 100.0 + i * true_period;
      std::vector<Message> out;
      parser.feed(b.data(), b.size(), out);
      const double received = sampled + 0.002 + jitter(rng);
      for (const auto& msg : out) {
        const auto* s = std::get_if<ImuSample>(&msg);
        if (s == nullptr) continue;
        double stamp;
        if (!stamper.stamp(s->stream_offset, received, stamp)) continue;
        ASSERT_GT(stamp, last);
        last = stamp;
        const int index = sampleIndex(*s);
        // index counts modulo 30000: i - index is a multiple of 30000
        const int j = i - ((i - index) / 30000) * 30000;
        if (i > n * 25 / 60) {
          worst = std::max(worst, std::fabs(stamp - (100.0 + j * true_period)));
          ++stamped;
        }
      }
    }
    EXPECT_GT(stamped, n * 35 / 60 * 7 / 10) << k.true_rate;  // about 80% of the samples intact
    EXPECT_LT(worst, 0.008) << k.true_rate;
    // The mapping's skew: the true period over the clock's (1 when the clock learnt it).
    const ByteClock& clock = stamper.clock();
    const DeviceTimeMapper& mapper = stamper.mapper();
    EXPECT_NEAR(mapper.skew(), 1.0 / (clock.period() * k.true_rate), 2e-4) << k.true_rate;
    EXPECT_EQ(mapper.resets(), 0u) << k.true_rate;
    EXPECT_EQ(clock.rateChanges(), 0u) << k.true_rate;  // jitter and corruption are no change
    std::printf(
        "[ FIGURE ] witmotion byte clock, %.1f Hz module read at a nominal %.0f Hz, 1%% corrupt "
        "bytes, 0-40 ms jitter: worst stamp error %.2f ms over %d samples, rate estimated %.2f "
        "Hz\n",
        k.true_rate, k.nominal_rate, worst * 1e3, stamped, 1.0 / (clock.period() * mapper.skew()));
  }
}

namespace {

// A module streaming at rate_a Hz for `seconds_a`, then set to rate_b Hz (by another program:
// the same 33 bytes per period, no gap in the stream) for `seconds_b`; delivered 2 ms + 0-40 ms
// late. The sampling instant of each arrival in `sampled`.
std::vector<Arrival> arrivalsWithRateChange(double rate_a, double seconds_a, double rate_b,
                                            double seconds_b, unsigned seed,
                                            std::vector<double>* sampled) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(0.0, 0.040);
  std::vector<Arrival> out;
  sampled->clear();
  double last = 0.0;
  const int n_a = static_cast<int>(rate_a * seconds_a), n_b = static_cast<int>(rate_b * seconds_b);
  for (int i = 0; i < n_a + n_b; ++i) {
    const double at = i < n_a ? 50.0 + i / rate_a : 50.0 + seconds_a + (i - n_a) / rate_b;
    const double host = std::max(at + 0.002 + jitter(rng), last);
    last = host;
    out.push_back({1000 + 33ull * i, host});
    sampled->push_back(at);
  }
  return out;
}

}  // namespace

// The module set to another rate while connected (its vendor's app, not the driver): the clock
// measures the arrivals again every 2 s, chooses the new period within three checks of the
// change (one sees it, the next, wholly after it, measures it) and counts on from the last
// sample's device time (no jump, no going back); at the old period
// the samples would be counted half (or twice) as far apart as they are.
TEST(ByteClock, FollowsARateChangeWhileConnected) {
  struct Case {
    double a, b;
  };
  for (const Case& k : {Case{100.0, 50.0}, Case{100.0, 200.0}, Case{10.0, 100.0}}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      std::vector<double> at;
      const auto in = arrivalsWithRateChange(k.a, 10.0, k.b, 12.0, seed, &at);
      ByteClock c(1.0 / 100.0, witmotionStreamRates());
      std::vector<double> t(in.size(), std::nan(""));
      std::size_t changed_at = in.size();
      for (std::size_t i = 0; i < in.size(); ++i) {
        double d;
        if (c.deviceTime(in[i].offset, in[i].host, d)) t[i] = d;
        if (c.rateChanges() > 0 && changed_at == in.size()) changed_at = i;
      }
      EXPECT_EQ(c.rateChanges(), 1u) << k.a << " -> " << k.b << " seed " << seed;
      EXPECT_DOUBLE_EQ(c.period(), 1.0 / k.b) << k.a << " -> " << k.b;
      ASSERT_LT(changed_at, in.size());
      // Chosen within three checks (6 s, plus the 8 periods a check needs) of the change.
      EXPECT_LT(at[changed_at] - (50.0 + 10.0), 6.0 + 8.0 / k.b) << k.a << " -> " << k.b;
      EXPECT_GT(at[changed_at], 50.0 + 10.0) << k.a << " -> " << k.b;  // never before it
      for (std::size_t i = 1; i < in.size(); ++i) {
        if (std::isnan(t[i - 1])) continue;
        ASSERT_GT(t[i], t[i - 1]) << i;
        // Device time spacing: the true one outside the span where the change was being
        // measured (from the change to its detection).
        if (at[i - 1] >= 60.0 && i <= changed_at) continue;
        EXPECT_NEAR(t[i] - t[i - 1], at[i] - at[i - 1], 1e-9) << k.a << " -> " << k.b << " " << i;
      }
    }
  }
}

// Through the stamper (as imu_driver): a 200 Hz module set to 50 Hz while connected, 0-40 ms
// jitter. Two seconds after the clock chose the new period the stamps are within 10 ms of the
// sampling instants again (the mapping restarts at the change); they never go back.
TEST(ByteClock, StamperFollowsARateChangeWhileConnected) {
  for (const double b : {50.0, 100.0}) {
    std::vector<double> at;
    const auto in = arrivalsWithRateChange(200.0, 15.0, b, 20.0, 4, &at);
    ByteClockStamper stamper(1.0 / 200.0, witmotionStreamRates());
    double last = -1.0, worst_before = 0.0, worst_after = 0.0, settled = 0.0;
    for (std::size_t i = 0; i < in.size(); ++i) {
      double stamp;
      if (!stamper.stamp(in[i].offset, in[i].host, stamp)) continue;
      ASSERT_GT(stamp, last);
      // Never after the receive time but for the mapping's 1 us steps (arrivals at one host time).
      ASSERT_LE(stamp, in[i].host + 1e-4);
      last = stamp;
      if (stamper.clock().rateChanges() > 0 && settled == 0.0) settled = at[i] + 2.0;
      const double err = std::fabs(stamp - at[i]);
      if (at[i] > 60.0 && at[i] < 65.0) worst_before = std::max(worst_before, err);
      if (settled > 0.0 && at[i] > settled) worst_after = std::max(worst_after, err);
    }
    ASSERT_GT(settled, 0.0) << b;
    EXPECT_LT(worst_before, 0.010) << b;
    EXPECT_LT(worst_after, 0.010) << b;
    EXPECT_DOUBLE_EQ(stamper.clock().period(), 1.0 / b);
    std::printf(
        "[ FIGURE ] witmotion byte clock, 200 Hz module set to %.0f Hz while connected: the new "
        "period chosen %.2f s after the change; stamps 2 s later within %.1f ms (before it %.1f "
        "ms)\n",
        b, settled - 2.0 - 65.0, worst_after * 1e3, worst_before * 1e3);
  }
}
