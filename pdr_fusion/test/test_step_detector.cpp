#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pdr_fusion/step_detector.h"

namespace pdr_fusion {
namespace {

constexpr double kG = 9.80665;

// Forward and vertical acceleration oscillating once per step at `f` Hz for `seconds`, and
// |f| - g = b sin(...).
std::vector<StepEvent> run(StepDetector& d, double f, double seconds, double moving_index = 1.0,
                           double t0 = 0.0, double b = 2.0) {
  std::vector<StepEvent> out;
  const double dt = 0.01;
  for (int i = 0; i <= static_cast<int>(seconds / dt); ++i) {
    const double t = t0 + i * dt;
    const double s = std::sin(2 * M_PI * f * (t - t0));
    StepInput in;
    in.t = t;
    in.dt = i == 0 ? 0.0 : dt;
    in.forward_accel = 1.5 * s;
    in.vertical_accel = 2.0 * s;
    in.specific_force_norm = kG + b * s;
    in.heading = 0.7;
    in.moving_index = moving_index;
    d.update(in, out);
  }
  return out;
}

TEST(StepDetector, ForwardVelocityCountsOneStepPerOscillation) {
  StepDetector d{StepDetectorConfig{}};
  const auto steps = run(d, 1.8, 20.0);
  // 36 oscillations; the first one or two feed the filters' start-up.
  EXPECT_GE(steps.size(), 34u);
  EXPECT_LE(steps.size(), 36u);
  for (std::size_t i = 3; i < steps.size(); ++i) {
    EXPECT_NEAR(steps[i].frequency, 1.8, 0.02) << i;
    EXPECT_NEAR(steps[i].period, 1 / 1.8, 0.011) << i;
    EXPECT_NEAR(steps[i].heading, 0.7, 1e-9);
    // strength = integral over one period of |2 sin| = 2 * 2 / (pi f).
    EXPECT_NEAR(steps[i].strength, 4.0 / (M_PI * 1.8), 0.03) << i;
    EXPECT_NEAR(steps[i].vertical_p2p, 4.0, 0.05) << i;
    EXPECT_EQ(steps[i].index, i);
  }
}

TEST(StepDetector, VerticalAccelerationDetectorCountsTheSame) {
  StepDetectorConfig c;
  c.method = StepMethod::VerticalAcceleration;
  StepDetector d{c};
  const auto steps = run(d, 2.0, 15.0);
  EXPECT_GE(steps.size(), 29u);
  EXPECT_LE(steps.size(), 30u);
}

TEST(StepDetector, CombinedDetectorDoesNotDoubleCount) {
  // Both signals peak once per step; the cadence limit keeps one event per step.
  StepDetectorConfig c;
  c.method = StepMethod::Combined;
  StepDetector d{c};
  const auto steps = run(d, 2.0, 15.0);
  EXPECT_GE(steps.size(), 29u);
  EXPECT_LE(steps.size(), 30u);
}

TEST(StepDetector, NoStepsWhileTheMovingIndexSaysStill) {
  StepDetector d{StepDetectorConfig{}};
  EXPECT_TRUE(run(d, 1.8, 10.0, -0.5).empty());
}

TEST(StepDetector, CadenceLimitRejectsADoubleOscillation) {
  // 1.8 Hz steps with a second harmonic strong enough to add an extra peak in each step:
  // the velocity has two maxima per period, the cadence-following limit keeps one.
  StepDetector d{StepDetectorConfig{}};
  std::vector<StepEvent> out;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * 0.01;
    StepInput in;
    in.t = t;
    in.dt = i == 0 ? 0.0 : 0.01;
    const double w = 2 * M_PI * 1.8;
    in.forward_accel = 1.5 * std::sin(w * t) + 2.2 * std::sin(3 * w * t);
    in.specific_force_norm = kG;
    in.moving_index = 1.0;
    d.update(in, out);
  }
  EXPECT_GE(out.size(), 34u);
  EXPECT_LE(out.size(), 37u);
}

TEST(StepDetector, GaitInitiationShufflesBeforeTheFirstHeelStrikeAreNotSteps) {
  // Standing, then a forward sway just before the walk proper starts at 1.8 Hz (a weight shift
  // before toe-off): one quick velocity bump from rest, peaking 0.1 s before the walk starts,
  // 0.38 s before the walk's first peak: too close for the walker's cadence (0.56 s); the start
  // check drops it.
  auto runWithSway = [](const StepDetectorConfig& c) {
    StepDetector d{c};
    std::vector<StepEvent> out;
    const double f = 1.8, t_walk = 3.0, t_sway = t_walk - 0.2;
    for (int i = 0; i <= 1500; ++i) {
      const double t = i * 0.01;
      StepInput in;
      in.t = t;
      in.dt = i == 0 ? 0.0 : 0.01;
      in.specific_force_norm = kG;
      in.moving_index = t > t_sway - 0.2 ? 1.0 : -1.0;
      if (t >= t_sway && t < t_walk)
        in.forward_accel = 4.0 * std::sin(2 * M_PI * 5.0 * (t - t_sway));
      if (t >= t_walk) in.forward_accel = 1.5 * std::sin(2 * M_PI * f * (t - t_walk));
      d.update(in, out);
    }
    d.finish(out);
    return std::make_pair(out, d.rejectedAtStart());
  };
  StepDetectorConfig off;
  off.start_cadence_fraction = 0.0;
  const auto [without, rejected_off] = runWithSway(off);
  const auto [with, rejected] = runWithSway(StepDetectorConfig{});
  EXPECT_EQ(rejected_off, 0u);
  // Without the check the sway is one extra step; with it, one step fewer, and the first step
  // kept is on the walk (its heel strike is after t_walk).
  ASSERT_FALSE(without.empty());
  ASSERT_FALSE(with.empty());
  EXPECT_LT(without.front().t, 3.0);
  EXPECT_EQ(rejected, 1u);
  EXPECT_EQ(with.size() + 1, without.size());
  EXPECT_GT(with.front().t, 3.0);
  for (std::size_t i = 0; i < with.size(); ++i) EXPECT_EQ(with[i].index, i);
}

TEST(StepDetector, AShortBoutIsEmittedWhenItEndsOrAtTheEndOfInput) {
  // Two steps, then standing: fewer than kStartSteps, the bout's cadence is never known; the
  // steps come out when the bout times out (here: at finish()).
  StepDetector d{StepDetectorConfig{}};
  std::vector<StepEvent> out;
  for (int i = 0; i <= 150; ++i) {
    const double t = i * 0.01;
    StepInput in;
    in.t = t;
    in.dt = i == 0 ? 0.0 : 0.01;
    in.specific_force_norm = kG;
    in.moving_index = 1.0;
    in.forward_accel = t < 1.2 ? 1.5 * std::sin(2 * M_PI * 1.8 * t) : 0.0;
    d.update(in, out);
  }
  EXPECT_TRUE(out.empty());  // held
  d.finish(out);
  EXPECT_GE(out.size(), 1u);
  EXPECT_LE(out.size(), 2u);
}

TEST(StepDetector, BridgesAGapWhileWalkingFromTheCadence) {
  StepDetector d{StepDetectorConfig{}};
  auto before = run(d, 2.0, 10.0);
  ASSERT_GE(before.size(), 18u);
  // 1.0 s without data at 2 Hz: two heel strikes fell in the gap.
  const double last_t = 10.0;
  const auto bridged = d.bridgeGap(last_t, last_t + 1.0);
  const double expected = std::round((last_t + 1.0 - before.back().t) / 0.5);
  EXPECT_EQ(bridged.size(), static_cast<std::size_t>(expected));
  EXPECT_GE(bridged.size(), 2u);
  for (const auto& e : bridged) EXPECT_NEAR(e.period, 0.5, 0.01);
  EXPECT_EQ(d.bridgedCount(), bridged.size());
  // Standing before a gap: nothing inferred.
  StepDetector still{StepDetectorConfig{}};
  run(still, 2.0, 5.0, -1.0);
  EXPECT_TRUE(still.bridgeGap(5.0, 6.0).empty());
}

}  // namespace
}  // namespace pdr_fusion
