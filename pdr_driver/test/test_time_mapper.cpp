#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <variant>

#include "pdr_driver/sequence_tracker.h"
#include "pdr_driver/time_mapper.h"
#include "pdr_driver/witmotion.h"

using namespace pdr_driver;

TEST(SequenceTracker, WrapAndGaps) {
  SequenceTracker t(16);
  EXPECT_EQ(t.update(65534), 0u);
  EXPECT_EQ(t.update(65535), 0u);
  EXPECT_EQ(t.update(0), 0u);
  EXPECT_EQ(t.unwrapped(), 65536u);
  EXPECT_EQ(t.update(5), 4u);
  EXPECT_EQ(t.unwrapped(), 65541u);
  EXPECT_EQ(t.update(3), 0u);  // backwards: restart
  EXPECT_EQ(t.update(4), 0u);
  SequenceTracker b(8);
  b.update(250);
  EXPECT_EQ(b.update(2), 7u);  // 251..255, 0, 1
}

// Device clock 80 ppm fast against the host, Bluetooth delay 5 ms + up to 40 ms uniform, with
// occasional 60 ms bursts. The mapped stamps must follow the true sampling instants within a
// few ms once the window has filled, never go backwards, never lie after the receive time.
TEST(DeviceTimeMapper, AbsorbsJitterAndEstimatesDrift) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(0.0, 0.040);
  std::bernoulli_distribution burst(0.02);
  const double drift = 80e-6, host0 = 1000.0, rate = 100.0;
  DeviceTimeMapper m;
  double last = -1e9, worst_late = 0.0;
  int checked = 0;
  for (int i = 0; i < 100 * 60; ++i) {
    const double device = 5.0 + i / rate;
    const double truth = host0 + device * (1.0 - drift);
    const double receive = truth + 0.005 + jitter(rng) + (burst(rng) ? 0.060 : 0.0);
    const double out = m.map(device, receive);
    ASSERT_GT(out, last);
    ASSERT_LE(out, receive);
    last = out;
    if (i > 100 * 25) {
      worst_late = std::max(worst_late, std::fabs(out - truth));
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  // The minimum delay (5 ms) is not observable: stamps are late by it, plus a little.
  EXPECT_LT(worst_late, 0.010);
  EXPECT_NEAR(m.skew(), 1.0 - drift, 20e-6);
  EXPECT_EQ(m.resets(), 0u);
  // convert() gives the same mapping without feeding the fit.
  EXPECT_NEAR(m.convert(5.0 + 6000 / rate), host0 + (5.0 + 6000 / rate) * (1.0 - drift), 0.010);
  EXPECT_EQ(m.resets(), 0u);
}

TEST(DeviceTimeMapper, DeviceRestartResetsWithoutGoingBackwards) {
  DeviceTimeMapper m;
  double last = 0.0;
  for (int i = 0; i < 500; ++i) last = m.map(100.0 + i * 0.01, 50.0 + i * 0.01 + 0.003);
  const double after = m.map(0.0, 50.0 + 500 * 0.01 + 0.003);  // module rebooted
  EXPECT_GT(after, last);
  EXPECT_EQ(m.resets(), 1u);
  double t = after;
  for (int i = 1; i < 100; ++i) {
    const double o = m.map(i * 0.01, 50.0 + (500 + i) * 0.01 + 0.003);
    EXPECT_GT(o, t);
    t = o;
  }
  EXPECT_NEAR(t, 50.0 + 599 * 0.01, 0.004);
}

// The link stalls for 3 s and then delivers the backlog at once: the backlog keeps the device
// clock's spacing and the mapping is not restarted.
TEST(DeviceTimeMapper, BacklogAfterAStallKeepsDeviceSpacing) {
  DeviceTimeMapper m;
  const double host0 = 500.0;
  for (int i = 0; i < 1000; ++i) m.map(i * 0.01, host0 + i * 0.01 + 0.004);
  const double burst_at = host0 + 13.0;  // frames 1000..1299 were sampled during the stall
  double prev = 0.0;
  for (int i = 1000; i < 1300; ++i) {
    const double out = m.map(i * 0.01, burst_at);
    EXPECT_NEAR(out, host0 + i * 0.01 + 0.004, 0.002) << i;
    if (i > 1000) {
      EXPECT_NEAR(out - prev, 0.01, 1e-6);
    }
    prev = out;
  }
  EXPECT_EQ(m.resets(), 0u);
}

TEST(ByteClock, LearnsBytesPerPeriodAndCountsThroughDrops) {
  ByteClock c(0.005);
  double t = -1;
  uint64_t off = 1000;
  int learned_at = -1;
  for (int i = 0; i < 20; ++i, off += 33) {
    if (i == 3) continue;  // a dropped sample before learning: weakens, does not confuse
    if (c.deviceTime(off, t) && learned_at < 0) learned_at = i;
  }
  EXPECT_EQ(c.bytesPerPeriod(), 33u);
  ASSERT_GE(learned_at, 0);
  ASSERT_TRUE(c.deviceTime(off + 5 * 33, t));  // 5 periods dropped
  double t0;
  ASSERT_TRUE(c.deviceTime(1000 + learned_at * 33, t0));
  EXPECT_NEAR(t - t0, (20 + 5 - learned_at) * 0.005, 1e-12);
}

// WitMotion has no counter: at 200 Hz with 1% corrupted bytes (a fifth of the samples lost) and
// 0-40 ms Bluetooth jitter, the byte clock plus mapping stamps every published sample within
// a few ms of its true sampling instant, although the nominal rate is 0.3% off.
TEST(ByteClock, WitmotionStampsThroughCorruptionAndJitter) {
  std::mt19937 rng(3);
  std::bernoulli_distribution corrupt(0.01);
  std::uniform_int_distribution<int> delta(1, 255);
  std::uniform_real_distribution<double> jitter(0.0, 0.040);
  const double true_period = 1.0 / 199.4;  // the module's real rate
  WitmotionParser parser;
  ByteClock clock(1.0 / 200.0);  // the nominal rate
  TimeMapperConfig mc;           // as the node configures it for the byte clock
  mc.max_drift = 0.05;
  mc.min_drift_span = 10.0;
  DeviceTimeMapper mapper(mc);
  double worst = 0.0, last = -1.0;
  int stamped = 0;
  for (int i = 0; i < 200 * 60; ++i) {
    std::vector<uint8_t> b;
    const auto a = encodeWitmotionFrame(0x51, static_cast<int16_t>(i % 30000), 0, 2048, 0);
    const auto w = encodeWitmotionFrame(0x52, 0, 0, 0, 0);
    const auto m = encodeWitmotionFrame(0x54, 1, 2, 3, 0);
    b.insert(b.end(), a.begin(), a.end());
    b.insert(b.end(), w.begin(), w.end());
    b.insert(b.end(), m.begin(), m.end());
    for (auto& x : b)
      if (corrupt(rng)) x = static_cast<uint8_t>(x + delta(rng));
    const double sampled = 100.0 + i * true_period;
    std::vector<Message> out;
    parser.feed(b.data(), b.size(), out);
    const double received = sampled + 0.002 + jitter(rng);
    for (const auto& msg : out) {
      const auto* s = std::get_if<ImuSample>(&msg);
      if (s == nullptr) continue;
      double d;
      if (!clock.deviceTime(s->stream_offset, d)) continue;
      const double stamp = mapper.map(d, received);
      ASSERT_GT(stamp, last);
      last = stamp;
      const int index = static_cast<int>(std::lround(s->accel.x() / (16 * 9.80665 / 32768)));
      // index counts modulo 30000 (60 s at 200 Hz): i - index is a multiple of 30000
      const int k = i - ((i - index) / 30000) * 30000;
      if (i > 200 * 25) {
        worst = std::max(worst, std::fabs(stamp - (100.0 + k * true_period)));
        ++stamped;
      }
    }
  }
  EXPECT_GT(stamped, 200 * 35 * 7 / 10);  // 35 s checked, about 80% of the samples intact
  EXPECT_LT(worst, 0.008);
  EXPECT_NEAR(mapper.skew(), 200.0 / 199.4, 2e-4);
  EXPECT_EQ(mapper.resets(), 0u);
  std::printf(
      "[ FIGURE ] witmotion byte clock, 1%% corrupt bytes, 0-40 ms jitter: worst stamp "
      "error %.2f ms over %d samples, rate estimated %.2f Hz (true 199.40)\n",
      worst * 1e3, stamped, 200.0 / mapper.skew());
}

TEST(BurstStamper, SpreadsABurstBackAtThePeriod) {
  BurstStamper b(0.01);
  EXPECT_DOUBLE_EQ(b.stamp(10.0, 0, 3), 9.98);
  EXPECT_DOUBLE_EQ(b.stamp(10.0, 1, 3), 9.99);
  EXPECT_DOUBLE_EQ(b.stamp(10.0, 2, 3), 10.0);
  const double next = b.stamp(10.001, 0, 2);  // would be 9.991: kept after 10.0
  EXPECT_GT(next, 10.0);
}
