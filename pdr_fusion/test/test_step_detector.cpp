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
    if (auto e = d.update(in)) out.push_back(*e);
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
    if (auto e = d.update(in)) out.push_back(*e);
  }
  EXPECT_GE(out.size(), 34u);
  EXPECT_LE(out.size(), 37u);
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
