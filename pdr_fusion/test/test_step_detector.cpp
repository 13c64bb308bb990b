#include <gtest/gtest.h>

#include <algorithm>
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

TEST(StepDetector, APeakRightAfterTheMotionOnsetIsNoHeelStrike) {
  // The moving index rises at 2.8 s with a quick forward push (the anticipatory postural
  // adjustment) whose velocity peaks 0.1 s later; the walk at 1.8 Hz (period 0.556 s) starts at
  // 3.2 s, its first velocity peak 0.58 s after the push's: far enough for the interval check
  // (0.75 x 0.556 = 0.42 s), but the push came 0.1 s after the onset, less than half a period
  // (the swing of a first step alone takes longer): not a heel strike.
  auto runWithPush = [](const StepDetectorConfig& c) {
    StepDetector d{c};
    std::vector<StepEvent> out;
    const double f = 1.8, t_on = 2.8, t_walk = 3.2;
    for (int i = 0; i <= 1500; ++i) {
      const double t = i * 0.01;
      StepInput in;
      in.t = t;
      in.dt = i == 0 ? 0.0 : 0.01;
      in.specific_force_norm = kG;
      in.moving_index = t >= t_on ? 1.0 : -1.0;
      if (t >= t_on && t < t_on + 0.2)
        in.forward_accel = 4.0 * std::sin(2 * M_PI * 5.0 * (t - t_on));
      if (t >= t_walk) in.forward_accel = 1.5 * std::sin(2 * M_PI * f * (t - t_walk));
      d.update(in, out);
    }
    d.finish(out);
    return std::make_pair(out, d.rejectedAtStart());
  };
  StepDetectorConfig off;
  off.start_onset_fraction = 0.0;
  const auto [without, rejected_off] = runWithPush(off);
  const auto [with, rejected] = runWithPush(StepDetectorConfig{});
  ASSERT_FALSE(without.empty());
  ASSERT_FALSE(with.empty());
  EXPECT_EQ(rejected_off, 0u);
  EXPECT_LT(without.front().t, 3.2);  // the push counted as a step
  EXPECT_EQ(rejected, 1u);
  EXPECT_EQ(with.size() + 1, without.size());
  EXPECT_GT(with.front().t, 3.2);
  for (std::size_t i = 0; i < with.size(); ++i) EXPECT_EQ(with[i].index, i);
}

// Walking at 1.8 Hz with the pelvis' lateral sway (one sign change of the lateral velocity per
// step); from t_pivot the forward oscillation pauses for one period (a pivot step that leaves
// no forward-velocity peak) while the walker turns at `yaw_rate` from 0.5 s before to 1 s after.
std::vector<StepEvent> runPivot(StepDetector& d, double yaw_rate, bool sway = true) {
  std::vector<StepEvent> out;
  const double f = 1.8, period = 1.0 / f, t_pivot = 10.0 * period;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 0.01;
    StepInput in;
    in.t = t;
    in.dt = i == 0 ? 0.0 : 0.01;
    const bool pivot = t >= t_pivot && t < t_pivot + period;
    in.forward_accel = pivot ? 0.0 : 1.5 * std::sin(2 * M_PI * f * t);
    in.lateral_accel = sway ? 0.5 * std::sin(M_PI * f * t) : 0.0;
    in.specific_force_norm = kG + 2.0 * std::sin(2 * M_PI * f * t);
    in.yaw_rate = t >= t_pivot - 0.5 && t < t_pivot + 1.0 ? yaw_rate : 0.0;
    in.moving_index = 1.0;
    d.update(in, out);
  }
  d.finish(out);
  return out;
}

TEST(StepDetector, APivotStepInATurnIsInferredFromTheCadenceAndTheLateralSway) {
  StepDetector straight{StepDetectorConfig{}};
  const auto base = runPivot(straight, 0.0);  // no turn: the pause is no pivot, nothing inferred
  EXPECT_EQ(straight.turnFilledSteps(), 0u);
  StepDetector turning{StepDetectorConfig{}};
  const auto filled = runPivot(turning, 1.5);  // 86 deg/s
  EXPECT_EQ(turning.turnFilledSteps(), 1u);
  ASSERT_EQ(filled.size(), base.size() + 1);
  // The inferred step lies half-way in the two-period interval, the interval split in two.
  const double period = 1.0 / 1.8;
  int found = 0;
  for (std::size_t i = 1; i + 1 < filled.size(); ++i) {
    EXPECT_EQ(filled[i].index, i);
    double nearest = 1e9;
    for (const StepEvent& b : base) nearest = std::min(nearest, std::abs(b.t - filled[i].t));
    if (nearest < 0.05) continue;  // a detected step, as without the turn
    ++found;
    EXPECT_NEAR(filled[i].t - filled[i - 1].t, filled[i + 1].t - filled[i].t, 1e-9);
    EXPECT_NEAR(filled[i].period, period, 0.1 * period);
    EXPECT_NEAR(filled[i + 1].period, period, 0.1 * period);
    EXPECT_NEAR(filled[i].t, 10.5 * period, 0.5 * period);  // in the pivot's period
  }
  EXPECT_EQ(found, 1);
  // Without the lateral sway (no second swing in the interval) or with the option off: nothing.
  StepDetector no_sway{StepDetectorConfig{}};
  EXPECT_EQ(runPivot(no_sway, 1.5, false).size(), base.size());
  EXPECT_EQ(no_sway.turnFilledSteps(), 0u);
  StepDetectorConfig off;
  off.turn_fill_ratio = 0.0;
  StepDetector d_off{off};
  EXPECT_EQ(runPivot(d_off, 1.5).size(), base.size());
}

// runPivot with the sway given as the lateral velocity 0.1 sin(pi f t / steps_per_change +
// phase) [m/s]: one sign change per step (steps_per_change = 1), wherever the changes fall
// against the heel strikes, or one per two steps (2: the same foot stands through two steps,
// as when the other one turns on the spot and steps twice).
std::vector<StepEvent> runPivotSway(StepDetector& d, double phase, double steps_per_change) {
  std::vector<StepEvent> out;
  const double f = 1.8, period = 1.0 / f, t_pivot = 10.0 * period, dt = 0.01;
  auto lateral = [&](double t) { return 0.1 * std::sin(M_PI * f * t / steps_per_change + phase); };
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * dt;
    StepInput in;
    in.t = t;
    in.dt = i == 0 ? 0.0 : dt;
    const bool pivot = t >= t_pivot && t < t_pivot + period;
    in.forward_accel = pivot ? 0.0 : 1.5 * std::sin(2 * M_PI * f * t);
    in.lateral_accel = i == 0 ? 0.0 : (lateral(t) - lateral(t - dt)) / dt;
    in.specific_force_norm = kG + 2.0 * std::sin(2 * M_PI * f * t);
    in.yaw_rate = t >= t_pivot - 0.5 && t < t_pivot + 1.0 ? 1.5 : 0.0;
    in.moving_index = 1.0;
    d.update(in, out);
  }
  d.finish(out);
  return out;
}

TEST(StepDetector, APivotStepsSwingsAreCountedFromHeelStrikeToHeelStrike) {
  // The two periods between two detected heel strikes hold two of the sway's sign changes, one
  // per period: the pivot step is inferred wherever they fall, also just after a peak and
  // before its confirmation (the hysteresis' fall, ~0.06 s later here), where a count from the
  // confirmation on missed one. Where the changes fall (the band-pass s^2 / (s + wc)^2 of the
  // velocity leads by 2 atan(wc / w): 58 deg at the sway's 0.9 Hz, 31 deg at the step's
  // 1.8 Hz), in periods after the forward-velocity peaks: frac(-(phase + 0.75) / pi - 0.41),
  // 0.10 for phase = pi / 4 (between the peak and its confirmation). Phases 3 pi / 8 and
  // 11 pi / 8 are left out: their changes come 0.03 periods before a peak, a tie that either
  // interval may take.
  for (int k = 0; k < 16; ++k) {
    if (k % 8 == 3) continue;
    const double phase = k * M_PI / 8;
    StepDetector d{StepDetectorConfig{}};
    const auto steps = runPivotSway(d, phase, 1.0);
    EXPECT_EQ(d.turnFilledSteps(), 1u) << "phase " << phase;
    // One step per period of the 10 s walk, the pivot step included (the first from rest may
    // be held back by the start check: at least 16 of 18).
    EXPECT_GE(steps.size(), 16u) << "phase " << phase;
  }
  // One sign change per two steps: a two-period interval holds one, whatever the phase, so no
  // pivot step is inferred (the interval is one slow step, not two).
  for (int k = 0; k < 16; ++k) {
    const double phase = k * M_PI / 8;
    StepDetector d{StepDetectorConfig{}};
    runPivotSway(d, phase, 2.0);
    EXPECT_EQ(d.turnFilledSteps(), 0u) << "phase " << phase;
  }
}

// A walk at `f` Hz whose pelvis moves at a mean 1.2 m/s with a +-0.15 m/s oscillation per step,
// then (stop = true) decelerates to rest over one step period from t_stop on (the closing step)
// and stands still; or (stop = false) the oscillation just ends at the same speed. The walk is
// along the world x axis; with `yaw_rate` the walker turns on the spot at that rate from t_stop
// on for 2 s (a pause in a U-turn): the world acceleration a reaches the detector in the
// turning heading frame, forward a cos(psi) and lateral -a sin(psi).
std::vector<StepEvent> runStop(StepDetector& d, bool stop, double f = 1.8, double t_stop = 10.0,
                               double yaw_rate = 0.0) {
  std::vector<StepEvent> out;
  const double dt = 0.01, period = 1.0 / f, speed = 1.2;
  double psi = 0.0;
  for (int i = 0; i <= static_cast<int>((t_stop + 5.0) / dt); ++i) {
    const double t = i * dt;
    StepInput in;
    in.t = t;
    in.dt = i == 0 ? 0.0 : dt;
    double a = 0.0;
    if (t < t_stop) {
      a = 0.15 * 2 * M_PI * f * std::cos(2 * M_PI * f * t);
    } else if (stop && t < t_stop + period) {
      a = -speed / period;
    }
    in.yaw_rate = t >= t_stop && t < t_stop + 2.0 ? yaw_rate : 0.0;
    if (i > 0) psi += in.yaw_rate * dt;
    in.forward_accel = a * std::cos(psi);
    in.lateral_accel = -a * std::sin(psi);
    in.vertical_accel = a;
    in.specific_force_norm = kG + a;
    in.heading = psi;
    in.moving_index = t < t_stop + 2.0 ? 1.0 : -1.0;
    d.update(in, out);
  }
  d.finish(out);
  return out;
}

TEST(StepDetector, TheFiltersReturnToRestAfterAStopIsNoStepButTheClosingStepIsCounted) {
  const double f = 1.8, period = 1.0 / f, t_stop = 10.0;
  StepDetector plain{StepDetectorConfig{}};
  const auto base = runStop(plain, false, f, t_stop);  // no deceleration: nothing added
  EXPECT_EQ(plain.closingSteps(), 0u);
  ASSERT_GE(base.size(), 15u);
  // The high-passed velocity's overshoot after a stop: with both rules off a peak comes more
  // than one period after the stop (no heel strike: the pelvis is at rest by then).
  StepDetectorConfig off;
  off.stop_slow_fraction = 0.0;
  off.stop_trough_fraction = 0.0;
  off.rest_activity_fraction = 0.0;
  StepDetector d_off{off};
  const auto raw = runStop(d_off, true, f, t_stop);
  ASSERT_FALSE(raw.empty());
  EXPECT_GT(raw.back().t, t_stop + period + 0.3);
  // With the rules: the walk's steps and one closing step during the deceleration, no later one.
  // (This ideal stop's return falls by the hysteresis 0.3 s after its top, faster than on the
  // real walks' 0.4-0.8 s: the test takes half a period as the limit.)
  StepDetectorConfig on;
  on.stop_slow_fraction = 0.5;
  StepDetector d{on};
  const auto steps = runStop(d, true, f, t_stop);
  EXPECT_EQ(steps.size(), base.size() + 1);
  EXPECT_EQ(d.closingSteps(), 1u);
  ASSERT_FALSE(steps.empty());
  EXPECT_GT(steps.back().t, t_stop - 0.25 * period);
  EXPECT_LT(steps.back().t, t_stop + 1.25 * period);
  for (std::size_t i = 1; i < steps.size(); ++i) EXPECT_EQ(steps[i].index, i);
}

// runStop's walk and stop (the pelvis decelerates to rest over one period from t_stop, the
// closing step) with the lateral velocity: +- 0.15 m/s per stride with its extremes at the
// forward peaks (one swing per step, towards the new stance foot). After the last step's peak
// it either swings on to the other side once more and back to zero (`swing`: the closing
// step's weight shift, the extreme at t_stop + period / 4) or stays at zero from its next zero
// crossing (the pelvis centred over both feet, no weight shift). Velocity given, its derivative
// to the detector.
std::vector<StepEvent> runSwayStop(StepDetector& d, bool swing, double f = 1.8,
                                   double t_stop = 10.0) {
  std::vector<StepEvent> out;
  const double dt = 0.01, period = 1.0 / f, speed = 1.2, sway = 0.15;
  // Zero crossings of the lateral velocity: half a period before t_stop and half a period after.
  const double lateral_end = swing ? t_stop + 0.75 * period : t_stop - 0.25 * period;
  auto lateral = [&](double t) {
    return t < lateral_end ? sway * std::sin(M_PI * f * t + M_PI / 4) : 0.0;
  };
  double prev_l = lateral(0.0);
  for (int i = 0; i <= static_cast<int>((t_stop + 5.0) / dt); ++i) {
    const double t = i * dt;
    StepInput in;
    in.t = t;
    in.dt = i == 0 ? 0.0 : dt;
    double a = 0.0;
    if (t < t_stop) {
      a = 0.15 * 2 * M_PI * f * std::cos(2 * M_PI * f * t);
    } else if (t < t_stop + period) {
      a = -speed / period;
    }
    const double vl = lateral(t);
    in.forward_accel = a;
    in.lateral_accel = i == 0 ? 0.0 : (vl - prev_l) / dt;
    prev_l = vl;
    in.vertical_accel = a;
    in.specific_force_norm = kG + a;
    in.moving_index = t < t_stop + 2.0 ? 1.0 : -1.0;
    d.update(in, out);
  }
  d.finish(out);
  return out;
}

TEST(StepDetector, AClosingStepIsInferredFromThePelvisSwayingToTheOtherFoot) {
  const double f = 1.8, period = 1.0 / f, t_stop = 10.0;
  // Only the sway rule (the deceleration trough and the slow-peak rules off).
  StepDetectorConfig cfg;
  cfg.stop_trough_fraction = 0.0;
  cfg.stop_slow_fraction = 0.5;
  StepDetector recentred{cfg};
  const auto base =
      runSwayStop(recentred, false, f, t_stop);  // no swing after the last step: no step
  EXPECT_EQ(recentred.closingSteps(), 0u);
  ASSERT_GE(base.size(), 15u);
  EXPECT_LT(base.back().t, t_stop + 0.25 * period);  // the last walking step is the last one
  StepDetector swinging{cfg};
  const auto steps = runSwayStop(swinging, true, f, t_stop);
  EXPECT_EQ(swinging.closingSteps(), 1u);
  ASSERT_EQ(steps.size(), base.size() + 1);
  // One running period after the last step, and numbered on.
  EXPECT_NEAR(steps.back().t, steps[steps.size() - 2].t + period, 0.1 * period);
  EXPECT_NEAR(steps.back().period, period, 0.1 * period);
  for (std::size_t i = 1; i < steps.size(); ++i) EXPECT_EQ(steps[i].index, i);
  // The rule off: the swing alone adds nothing.
  cfg.stop_sway_fraction = 0.0;
  StepDetector off{cfg};
  EXPECT_EQ(runSwayStop(off, true, f, t_stop).size(), base.size());
  EXPECT_EQ(off.closingSteps(), 0u);
}

// A walk at 1.8 Hz (forward +-1.5 m/s^2, vertical +-2 m/s^2: the pelvis' bounce), standing still
// from t = 10 s, and 3 s later one forward push of the pelvis over 0.6 s (one sine cycle of
// 1 m/s^2): a weight shift while standing (`bounce` false: no vertical motion) or one step
// (`bounce` true: the same push with a step's vertical bounce, whose heel strike loads the
// pelvis). |f| from the components, as a sensor measures it. The moving index says moving
// throughout (as its 1 s window does right after a stop).
std::vector<StepEvent> runStandingPush(StepDetector& d, bool bounce) {
  std::vector<StepEvent> out;
  const double dt = 0.01, f = 1.8, t_stop = 10.0, t_push = 13.0, push = 0.6;
  for (int i = 0; i <= 1600; ++i) {
    const double t = i * dt;
    StepInput in;
    in.t = t;
    in.dt = i == 0 ? 0.0 : dt;
    if (t < t_stop) {
      const double s = std::sin(2 * M_PI * f * t);
      in.forward_accel = 1.5 * s;
      in.vertical_accel = 2.0 * s;
    } else if (t >= t_push && t < t_push + push) {
      const double s = std::sin(2 * M_PI * (t - t_push) / push);
      in.forward_accel = s;
      if (bounce) in.vertical_accel = 2.0 * std::sin(4 * M_PI * (t - t_push) / push);
    }
    in.specific_force_norm = std::hypot(in.forward_accel, kG + in.vertical_accel);
    in.heading = 0.0;
    in.moving_index = 1.0;
    d.update(in, out);
  }
  d.finish(out);
  return out;
}

TEST(StepDetector, AForwardPushWhileStandingIsNoStep) {
  // Without the standing check the weight shift's velocity peak is a step (a bout of one).
  StepDetectorConfig off;
  off.rest_activity_fraction = 0.0;
  StepDetector d_off{off};
  const auto raw = runStandingPush(d_off, false);
  ASSERT_GE(raw.size(), 16u);
  EXPECT_GT(raw.back().t, 13.0);
  const std::size_t walk = raw.size() - 1;
  // With it (default): |f| varied by about 0.005 m/s^2 over the push against about 1.4 m/s^2
  // over the walking steps: not counted.
  StepDetector d{StepDetectorConfig{}};
  const auto steps = runStandingPush(d, false);
  EXPECT_EQ(steps.size(), walk);
  EXPECT_EQ(d.restPeaksRejected(), 1u);
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.back().t, raw[walk - 1].t);
  // The same push with a step's vertical bounce is a step, with or without the check.
  StepDetector bounce{StepDetectorConfig{}};
  const auto stepped = runStandingPush(bounce, true);
  EXPECT_EQ(stepped.size(), walk + 1);
  EXPECT_EQ(bounce.restPeaksRejected(), 0u);
  EXPECT_GT(stepped.back().t, 13.0);
  EXPECT_LT(stepped.back().t, 13.6);
}

TEST(StepDetector, TheReturnToRestIsRecognisedWhileStandingWithoutTheSlowPeakRule) {
  // runStop's stop with the slow-peak rule off: the filter's overshoot after the stop is a peak
  // about one period after the closing step (see the test above), counted as a step without a
  // further rule. Over its last half period the walker stands (|f| constant): the standing
  // check alone rejects it, and the deceleration trough's rule counts the closing step once.
  const double f = 1.8, period = 1.0 / f, t_stop = 10.0;
  StepDetectorConfig off;
  off.stop_slow_fraction = 0.0;
  off.rest_activity_fraction = 0.0;
  StepDetector d_off{off};
  const auto raw = runStop(d_off, true, f, t_stop);
  ASSERT_GE(raw.size(), 16u);
  ASSERT_GT(raw.back().t, t_stop + period + 0.3);
  StepDetector plain{StepDetectorConfig{}};
  const auto base = runStop(plain, false, f, t_stop);  // no deceleration: no closing step
  StepDetectorConfig on = off;
  on.rest_activity_fraction = 0.05;
  StepDetector d{on};
  const auto steps = runStop(d, true, f, t_stop);
  EXPECT_EQ(d.restPeaksRejected(), 1u);
  EXPECT_EQ(d.closingSteps(), 1u);
  ASSERT_EQ(steps.size(), base.size() + 1);
  EXPECT_NEAR(steps.back().t, steps[steps.size() - 2].t + period, 0.1 * period);
  for (std::size_t i = 1; i < steps.size(); ++i) EXPECT_EQ(steps[i].index, i);
}

TEST(StepDetector, NoClosingStepIsInferredWhileTurningOnTheSpot) {
  // The stop rules read the heading frame's velocities; while the walker turns on the spot the
  // forward one falls as the heading turns away from the motion and the lateral one swings with
  // the rotation, with no closing step (the real walks: pauses of 2 s in U-turns with no
  // footstep, where the stop's trough and sway were seen). The trough rule, as in
  // TheFiltersReturnToRestAfterAStopIsNoStepButTheClosingStepIsCounted (slow peaks at half a
  // period).
  StepDetectorConfig cfg;
  cfg.stop_slow_fraction = 0.5;
  StepDetector straight{cfg};
  const auto stopped = runStop(straight, true);
  EXPECT_EQ(straight.closingSteps(), 1u);  // a straight stop: its closing step is inferred
  ASSERT_GE(stopped.size(), 16u);
  // Turning at 1.5 rad/s (86 deg/s, above turn_min_rate; a U-turn averages about 2 rad/s)
  // through the closing step's window: the same deceleration, no closing step; the walking
  // steps are the same.
  StepDetector turning{cfg};
  const auto turned = runStop(turning, true, 1.8, 10.0, 1.5);
  EXPECT_EQ(turning.closingSteps(), 0u);
  EXPECT_EQ(turned.size() + 1, stopped.size());
  // Turning slower than turn_min_rate (0.7 rad/s): a stop as any other.
  StepDetector slow{cfg};
  runStop(slow, true, 1.8, 10.0, 0.5);
  EXPECT_EQ(slow.closingSteps(), 1u);
}

}  // namespace
}  // namespace pdr_fusion
