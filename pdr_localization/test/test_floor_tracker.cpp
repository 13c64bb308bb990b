// FloorTracker on synthetic barometer data: a truth altitude profile turned into pressure by the
// isothermal column at 20 degC (scale height written out below, not taken from the code), with
// the noisiest BMP280 setting's noise and WitMotion's 1 Pa quantisation. Switch times are checked
// against the truth: the median of 5 lags a ramp by 2 samples and a first-order low-pass follows
// it tau behind, so the switch comes at the truth's crossing of the threshold + 2 samples +
// smoothing_time + hold_time.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "pdr_localization/floor_tracker.h"

using namespace pdr_localization;

namespace {

// R_d T / g = 287.05 * 293.15 / 9.80665 [m] at 20 degC, by hand.
constexpr double kScaleHeight20C = 8580.78;
constexpr double kSeaLevel = 101325.0;  // [Pa]
// BMP280 datasheet (BST-BMP280-DS001, Table 7): 26.4 cm RMS at ultra low power without the IIR
// filter, its noisiest setting; at 101325 Pa and 20 degC 1 Pa is 8.47 cm, so 3.1 Pa.
constexpr double kNoisePa = 0.264 / (kScaleHeight20C / kSeaLevel);
constexpr double kRate = 25.0;                // [Hz] a phone's or module's barometer
constexpr double kStairSpeed = 0.255;         // [m/s] 0.17 m a step at 1.5 steps/s
constexpr double kHourlyDrift = 100.0 / 3.0;  // [Pa/h] 1 hPa in 3 h (a falling barometer)

// A truth altitude profile: segments of constant vertical speed (or constant acceleration).
struct Segment {
  double duration;     // [s]
  double speed;        // [m/s] at the start
  double accel = 0.0;  // [m/s^2]
};

struct Walk {
  std::vector<Segment> segments;
  double z0 = 0.0;
  double height(double t) const {
    double z = z0;
    for (const Segment& s : segments) {
      const double d = std::min(t, s.duration);
      z += s.speed * d + 0.5 * s.accel * d * d;
      t -= s.duration;
      if (t <= 0.0) break;
    }
    return z;
  }
  double duration() const {
    double d = 0.0;
    for (const Segment& s : segments) d += s.duration;
    return d;
  }
  // The first time [s] at or after `from` the truth crosses z (searched at 1 ms).
  double crossing(double z, double from = 0.0) const {
    const bool up = height(from) < z;
    for (double t = from; t <= duration(); t += 1e-3)
      if (up ? height(t) >= z : height(t) <= z) return t;
    return std::numeric_limits<double>::infinity();
  }
};

struct Change {
  double t;
  int floor;
};

struct WalkResult {
  std::vector<Change> changes;
  FloorTrackerCounters counters;
  double final_altitude = 0.0;
};

// Feeds the walk at kRate with noise (seeded) and a pressure drift [Pa/h]; notes every change.
WalkResult feed(const Walk& walk, const FloorTrackerConfig& config, double noise_pa = kNoisePa,
                double drift_pa_per_h = 0.0, unsigned seed = 1) {
  FloorTracker tracker(config);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_pa);
  WalkResult result;
  int floor = tracker.floor();
  const long n = static_cast<long>(walk.duration() * kRate);
  for (long i = 0; i <= n; ++i) {
    const double t = i / kRate;
    const double base = kSeaLevel - drift_pa_per_h * t / 3600.0;
    const double p = base * std::exp(-walk.height(t) / kScaleHeight20C) + noise(rng);
    EXPECT_EQ(tracker.update(t, std::round(p)), PressureUpdate::kAccepted);
    if (tracker.floor() != floor) {
      floor = tracker.floor();
      result.changes.push_back({t, floor});
    }
  }
  result.counters = tracker.counters();
  result.final_altitude = tracker.altitude();
  return result;
}

FloorTrackerConfig building(std::vector<double> bounds = {0.0, 4.0, 8.0, 12.0}) {
  FloorTrackerConfig c;
  c.floor_bounds = std::move(bounds);
  return c;
}

// The expected switch: the truth crosses `z` (after `from`), then the median's lag (half its
// window less one sample), tau of lag and the hold.
double expectedSwitch(const Walk& w, double z, const FloorTrackerConfig& c, double from = 0.0) {
  const double median_lag = (FloorTracker::kMedianSamples - 1) / 2.0 / kRate;
  return w.crossing(z, from) + median_lag + c.smoothing_time + c.hold_time;
}

constexpr double kSwitchTolerance = 0.5;  // [s] noise at the crossing: 2.6 cm / 0.255 m/s = 0.1 s

}  // namespace

TEST(FloorTracker, ScaleHeightIsTheHypsometricOne) {
  EXPECT_NEAR(scaleHeight(20.0), kScaleHeight20C, 0.01);
  // With the standard atmosphere's mean temperature of its lowest 1000 m (15 - 6.5 / 2 degC),
  // the isothermal column reproduces the standard atmosphere's 1000 m: p = 89874.6 Pa there.
  EXPECT_NEAR(scaleHeight(11.75) * std::log(101325.0 / 89874.6), 1000.0, 1.0);
}

TEST(FloorTracker, ConfigOutsideItsRangeIsRefusedNamingTheField) {
  auto refused = [](FloorTrackerConfig c, const std::string& field) {
    try {
      FloorTracker t(c);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  FloorTrackerConfig c = building();
  c.change_fraction = 0.5;  // no hysteresis left
  refused(c, "change_fraction = 0.5 is outside (0.5, 1)");
  c = building();
  c.smoothing_time = 0.0;
  refused(c, "smoothing_time");
  c = building();
  c.hold_time = std::nan("");
  refused(c, "hold_time");
  c = building({0.0, 4.0, 4.0});
  refused(c, "floor_bounds[2]");
  c = building({0.0});
  refused(c, "floor_bounds");
  c = building();
  c.start_floor = 3;
  refused(c, "start_floor = 3 is outside [0, 2]");
  EXPECT_NO_THROW(FloorTracker{building()});
}

TEST(FloorTracker, StandingStillWithNoiseNeverSwitches) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Walk w{{{1800.0, 0.0}}};  // half an hour
    const WalkResult r = feed(w, building(), kNoisePa, 0.0, seed);
    EXPECT_TRUE(r.changes.empty()) << "seed " << seed;
    EXPECT_NEAR(r.final_altitude, 0.0, 0.15) << "seed " << seed;  // 5 sigma of 2.6 cm
    EXPECT_EQ(r.counters.rejected, 0u);
  }
}

TEST(FloorTracker, OneStoreyUpThenDownSwitchesAtThePredictedTimes) {
  const double climb = 4.0 / kStairSpeed;
  const Walk w{
      {{20.0, 0.0}, {climb, kStairSpeed}, {40.0, 0.0}, {climb, -kStairSpeed}, {40.0, 0.0}}};
  const FloorTrackerConfig c = building();
  const WalkResult r = feed(w, c);
  ASSERT_EQ(r.changes.size(), 2u);
  EXPECT_EQ(r.changes[0].floor, 1);
  EXPECT_NEAR(r.changes[0].t, expectedSwitch(w, 3.0, c), kSwitchTolerance);
  EXPECT_EQ(r.changes[1].floor, 0);
  // Down from floor 1: below 4 - 0.75 * 4 = 1 m.
  EXPECT_NEAR(r.changes[1].t, expectedSwitch(w, 1.0, c, 20.0 + climb + 1.0), kSwitchTolerance);
  EXPECT_EQ(r.counters.changes, 2u);
  EXPECT_EQ(r.counters.clamped, 0u);
  std::printf("[ FIGURE ] one storey: up at %.2f s (truth at 3 m %.2f s), down at %.2f s\n",
              r.changes[0].t, w.crossing(3.0), r.changes[1].t);
}

TEST(FloorTracker, TwoStoreysUpAndDownPassEachFloor) {
  const double climb = 8.0 / kStairSpeed;
  const Walk w{
      {{20.0, 0.0}, {climb, kStairSpeed}, {40.0, 0.0}, {climb, -kStairSpeed}, {40.0, 0.0}}};
  const FloorTrackerConfig c = building();
  const WalkResult r = feed(w, c);
  ASSERT_EQ(r.changes.size(), 4u);
  const double down_from = 20.0 + climb + 1.0;
  const int floors[] = {1, 2, 1, 0};
  // Thresholds: 3 m (0 -> 1), 7 m (1 -> 2), 5 m (2 -> 1), 1 m (1 -> 0).
  const double expected[] = {expectedSwitch(w, 3.0, c), expectedSwitch(w, 7.0, c),
                             expectedSwitch(w, 5.0, c, down_from),
                             expectedSwitch(w, 1.0, c, down_from)};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(r.changes[k].floor, floors[k]) << "change " << k;
    EXPECT_NEAR(r.changes[k].t, expected[k], kSwitchTolerance) << "change " << k;
  }
  std::printf(
      "[ FIGURE ] two storeys up and down: switch minus predicted %+.2f %+.2f %+.2f %+.2f s\n",
      r.changes[0].t - expected[0], r.changes[1].t - expected[1], r.changes[2].t - expected[2],
      r.changes[3].t - expected[3]);
}

TEST(FloorTracker, StoreysOfDifferentHeightsUseTheirOwn) {
  // A 5 m ground floor under a 3 m one: up at 0.75 * 5 = 3.75 m, then 5 + 2.25 = 7.25 m.
  const double climb = 8.0 / kStairSpeed;
  const Walk w{{{20.0, 0.0}, {climb, kStairSpeed}, {40.0, 0.0}}};
  const FloorTrackerConfig c = building({0.0, 5.0, 8.0, 11.0});
  const WalkResult r = feed(w, c);
  ASSERT_EQ(r.changes.size(), 2u);
  EXPECT_NEAR(r.changes[0].t, expectedSwitch(w, 3.75, c), kSwitchTolerance);
  EXPECT_NEAR(r.changes[1].t, expectedSwitch(w, 7.25, c), kSwitchTolerance);
  EXPECT_EQ(r.changes[1].floor, 2);
}

TEST(FloorTracker, PauseOnTheHalfLandingKeepsTheFloor) {
  const double half = 2.0 / kStairSpeed;
  const Walk w{{{20.0, 0.0}, {half, kStairSpeed}, {60.0, 0.0}, {half, -kStairSpeed}, {20.0, 0.0}}};
  const WalkResult r = feed(w, building());
  EXPECT_TRUE(r.changes.empty());
  EXPECT_EQ(r.counters.rereferences, 0u) << "re-referenced on the stairs";
}

TEST(FloorTracker, LiftFollowsAFastChange) {
  // Two storeys at 1.6 m/s, 1 m/s^2 at both ends (a traction lift).
  const double v = 1.6, a = 1.0, ramp = v / a, cruise = (8.0 - v * ramp) / v;
  const Walk w{{{20.0, 0.0}, {ramp, 0.0, a}, {cruise, v}, {ramp, v, -a}, {30.0, 0.0}}};
  ASSERT_NEAR(w.height(w.duration()), 8.0, 1e-9);
  const FloorTrackerConfig c = building();
  const WalkResult r = feed(w, c);
  ASSERT_FALSE(r.changes.empty());
  EXPECT_EQ(r.changes.back().floor, 2);
  // Not before the truth reached the threshold and the hold passed (causal)...
  EXPECT_GE(r.changes.front().t, w.crossing(3.0) + c.hold_time);
  // ...and on floor 2 at most hold + the lag's decay after the stop: at the stop the low-pass
  // is v tau behind, and it must come within (1 - f) h = 1 m of the level (above 7 m).
  const double stop = 20.0 + 2 * ramp + cruise;
  const double bound = stop + c.smoothing_time * std::log(v * c.smoothing_time / 1.0) + c.hold_time;
  EXPECT_LE(r.changes.back().t, bound + kSwitchTolerance);
  for (std::size_t k = 1; k < r.changes.size(); ++k)
    EXPECT_GT(r.changes[k].floor, r.changes[k - 1].floor);
  std::printf(
      "[ FIGURE ] lift 2 storeys at 1.6 m/s: %zu change(s), floor 2 at %.2f s (stop at "
      "%.2f s, bound %.2f s)\n",
      r.changes.size(), r.changes.back().t, stop, bound);
}

TEST(FloorTracker, DoorPressureSpikeDoesNotSwitch) {
  // Pressure spikes added to a walk on floor 0: a door slam (20 Pa for 0.5 s) and an extreme one
  // (120 Pa = 10 m for 1 s) that drives the low-pass past the 3 m threshold for less than the hold.
  auto run = [](const FloorTrackerConfig& c) {
    FloorTracker tracker(c);
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, kNoisePa);
    double peak = -1e9;
    for (long i = 0; i <= 60 * 25; ++i) {
      const double t = i / kRate;
      double spike = 0.0;
      if (t >= 20.0 && t < 20.5) spike = -20.0;
      if (t >= 40.0 && t < 41.0) spike = -120.0;
      tracker.update(t, std::round(kSeaLevel + spike + noise(rng)));
      peak = std::max(peak, tracker.altitude());
    }
    return std::make_pair(tracker.counters().changes, peak);
  };
  FloorTrackerConfig c = building();
  const auto held = run(c);
  EXPECT_EQ(held.first, 0u);
  EXPECT_GT(held.second, 3.0) << "the spike should cross the threshold (the hold is under test)";
  c.hold_time = 0.0;
  EXPECT_GE(run(c).first, 1u) << "without the hold the spike switches";
  std::printf("[ FIGURE ] 120 Pa door spike for 1 s: low-pass peak %.2f m, no switch\n",
              held.second);
}

TEST(FloorTracker, WildSamplesDoNotReachTheAltitude) {
  // Standing on floor 0: one sample 6 kPa low at 20 s (500 m up for that sample alone), two in a
  // row 6 kPa high at 40 s. Through the 2 s low-pass alone the first would lift the altitude by
  // 6000 / 101325 * 8581 m * (1 - exp(-0.04 / 2)) = 10 m and hold it past the 3 m line for
  // 2 ln(10 / 3) = 2.4 s, longer than the hold: a switch. The median of 5 never lets them in.
  FloorTracker tracker(building());
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, kNoisePa);
  double peak = 0.0, low = 0.0;
  for (long i = 0; i <= 60 * 25; ++i) {
    const double t = i / kRate;
    double p = std::round(kSeaLevel + noise(rng));
    if (i == 20 * 25) p -= 6000.0;
    if (i == 40 * 25 || i == 40 * 25 + 1) p += 6000.0;
    ASSERT_EQ(tracker.update(t, p), PressureUpdate::kAccepted);
    if (t > 6.0) {
      peak = std::max(peak, tracker.altitude());
      low = std::min(low, tracker.altitude());
    }
  }
  EXPECT_EQ(tracker.counters().changes, 0u);
  EXPECT_EQ(tracker.counters().spikes, 3u);
  // Noise alone: 2.6 cm RMS after the low-pass (file header).
  EXPECT_LT(peak, 0.15);
  EXPECT_GT(low, -0.15);
}

TEST(FloorTracker, DriftWithoutReReferenceSwitchesWhenPredicted) {
  // 1 hPa in 3 h = H / p * 100 Pa / 3 h = 2.82 m/h of apparent rise: a false switch when it has
  // added f h = 3 m, after 3 / 2.82 h = 63.8 min (+ tau + hold).
  FloorTrackerConfig c = building();
  c.rest_time = 0.0;
  const Walk w{{{4500.0, 0.0}}};
  const WalkResult r = feed(w, c, kNoisePa, kHourlyDrift);
  const double rate = kScaleHeight20C / kSeaLevel * kHourlyDrift / 3600.0;  // [m/s]
  const double predicted = 3.0 / rate + c.smoothing_time + c.hold_time;
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_EQ(r.changes[0].floor, 1);
  // The noise at a crossing this slow: 2.6 cm / 0.78 mm/s = 33 s.
  EXPECT_NEAR(r.changes[0].t, predicted, 150.0);
  std::printf(
      "[ FIGURE ] drift 1 hPa/3 h without re-reference: false switch at %.1f min "
      "(predicted %.1f)\n",
      r.changes[0].t / 60.0, predicted / 60.0);
}

TEST(FloorTracker, DriftWithReReferenceKeepsTheFloorAndStillClimbs) {
  // Three hours of the same drift standing on floor 0, then a storey: re-referenced at rest.
  const FloorTrackerConfig c = building();
  const double climb = 4.0 / kStairSpeed;
  const Walk w{{{10800.0, 0.0}, {climb, kStairSpeed}, {40.0, 0.0}}};
  const WalkResult r = feed(w, c, kNoisePa, kHourlyDrift);
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_EQ(r.changes[0].floor, 1);
  EXPECT_NEAR(r.changes[0].t, expectedSwitch(w, 3.0, c, 10000.0), kSwitchTolerance);
  EXPECT_GE(r.counters.rereferences, 100u);  // about every rest_time
  EXPECT_NEAR(r.final_altitude, 4.0, 0.2);
  std::printf(
      "[ FIGURE ] 3 h of 1 hPa/3 h drift at rest: %lu re-references, no false switch, the "
      "storey after it switched %+.2f s from the prediction\n",
      static_cast<unsigned long>(r.counters.rereferences),
      r.changes[0].t - expectedSwitch(w, 3.0, c, 10000.0));
}

TEST(FloorTracker, BadSamplesAreCountedAndNeverMoveIt) {
  FloorTracker t(building());
  for (int i = 0; i <= 250; ++i) t.update(i / kRate, kSeaLevel);  // 10 s on floor 0
  const double before = t.altitude();
  EXPECT_EQ(t.update(10.1, std::nan("")), PressureUpdate::kRejected);
  EXPECT_EQ(t.update(10.2, 0.0), PressureUpdate::kRejected);
  EXPECT_EQ(t.update(10.3, -5.0), PressureUpdate::kRejected);
  EXPECT_EQ(t.update(10.4, 200000.0), PressureUpdate::kRejected);
  EXPECT_EQ(t.update(std::numeric_limits<double>::infinity(), kSeaLevel),
            PressureUpdate::kRejected);
  EXPECT_EQ(t.counters().rejected, 5u);
  EXPECT_EQ(t.altitude(), before);
  // Time going back (a bag loop) while the altitude reads 5 m: not filtered, the hold restarts.
  const double p5 = kSeaLevel * std::exp(-5.0 / kScaleHeight20C);
  for (int i = 0; i < 50; ++i) t.update(11.0 + i / kRate, p5);  // 2 s: beyond 3 m, not held
  EXPECT_EQ(t.floor(), 0);
  const double mid = t.altitude();
  EXPECT_EQ(t.update(3.0, p5), PressureUpdate::kTimeNotRising);
  EXPECT_EQ(t.update(3.0, p5), PressureUpdate::kTimeNotRising);  // same stamp again
  EXPECT_EQ(t.counters().time_resets, 2u);
  EXPECT_EQ(t.altitude(), mid);
  // On the new time line the change still comes, a hold after its first sample.
  double changed = -1.0;
  for (int i = 1; i <= 250 && changed < 0; ++i) {
    t.update(3.0 + i / kRate, p5);
    if (t.floor() == 1) changed = 3.0 + i / kRate;
  }
  EXPECT_EQ(t.floor(), 1);
  EXPECT_GE(changed, 3.0 + 2.0);
  EXPECT_LE(changed, 3.0 + 2.0 + 0.1);  // not held back by the old time line
}

TEST(FloorTracker, ClimbingPastTheTopFloorIsClampedAndCountedOnce) {
  const double climb = 12.0 / kStairSpeed;
  const Walk w{{{20.0, 0.0}, {climb, kStairSpeed}, {60.0, 0.0}}};
  const WalkResult r = feed(w, building({0.0, 4.0, 8.0}));  // two floors
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_EQ(r.changes[0].floor, 1);
  EXPECT_EQ(r.counters.clamped, 1u);
}

TEST(FloorTracker, StartsOnTheGivenFloor) {
  FloorTrackerConfig c = building();
  c.start_floor = 2;
  const double climb = 4.0 / kStairSpeed;
  const Walk w{{{20.0, 0.0}, {climb, -kStairSpeed}, {40.0, 0.0}}};
  const WalkResult r = feed(w, c);
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_EQ(r.changes[0].floor, 1);
  EXPECT_NEAR(r.changes[0].t, expectedSwitch(w, -3.0, c), kSwitchTolerance);
  EXPECT_NEAR(r.final_altitude, 4.0, 0.2);  // floor_bounds' heights: level 8 m - 4 m
}
