#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pdr_driver/sequence_tracker.h"
#include "pdr_driver/time_mapper.h"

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

TEST(BurstStamper, SpreadsABurstBackAtThePeriod) {
  BurstStamper b(0.01);
  EXPECT_DOUBLE_EQ(b.stamp(10.0, 0, 3), 9.98);
  EXPECT_DOUBLE_EQ(b.stamp(10.0, 1, 3), 9.99);
  EXPECT_DOUBLE_EQ(b.stamp(10.0, 2, 3), 10.0);
  const double next = b.stamp(10.001, 0, 2);  // would be 9.991: kept after 10.0
  EXPECT_GT(next, 10.0);
}
