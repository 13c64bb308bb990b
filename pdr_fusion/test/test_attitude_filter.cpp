#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pdr_fusion/attitude_filter.h"
#include "pdr_fusion/config_error.h"

namespace pdr_fusion {
namespace {

constexpr double kG = 9.80665;
constexpr double kDeg = M_PI / 180.0;

Eigen::Vector3d stillAccel(const Eigen::Quaterniond& q) {
  return q.conjugate() * Eigen::Vector3d(0, 0, kG);
}

TEST(AttitudeFilter, InitialisesFromStillAccelerometerAtAnyTilt) {
  for (const double pitch_deg : {0.0, -56.0, 30.0, -86.0}) {
    const Eigen::Quaterniond q = quaternionFromEuler(20 * kDeg, pitch_deg * kDeg, 0.0);
    AttitudeFilter f{AttitudeConfig{}};
    bool init = false;
    for (int i = 0; i < 50; ++i) init = f.update(0.01, stillAccel(q), Eigen::Vector3d::Zero());
    ASSERT_TRUE(init);
    // The estimated "up" equals the true one.
    const Eigen::Vector3d up_est = f.quaternion().conjugate() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up_true = q.conjugate() * Eigen::Vector3d::UnitZ();
    EXPECT_LT(std::acos(std::min(1.0, up_est.dot(up_true))), 1e-6) << pitch_deg;
    EXPECT_FALSE(f.initialisedWhileMoving());
  }
}

TEST(AttitudeFilter, WaitsForStillSamplesAndTimesOut) {
  AttitudeConfig c;
  c.init_samples = 10;
  c.init_timeout = 1.0;
  AttitudeFilter f{c};
  // 50 moving samples (0.5 s): not initialised; the timeout at 1 s initialises, flagged.
  for (int i = 0; i < 50; ++i) {
    EXPECT_FALSE(f.update(0.01, Eigen::Vector3d(0, 0, kG + 3.0), Eigen::Vector3d::Zero()));
  }
  bool init = false;
  for (int i = 0; i < 60 && !init; ++i) {
    init = f.update(0.01, Eigen::Vector3d(0, 0, kG + 3.0), Eigen::Vector3d::Zero());
  }
  EXPECT_TRUE(init);
  EXPECT_TRUE(f.initialisedWhileMoving());
}

TEST(AttitudeFilter, ConstantGyroBiasLeavesNoSteadyTiltError) {
  // Second order: the integral term absorbs a constant bias. A first-order filter would keep
  // an error of bias / kp = 0.02 / 0.89 rad = 1.3 degrees.
  const Eigen::Quaterniond q = quaternionFromEuler(10 * kDeg, -40 * kDeg, 0.0);
  const Eigen::Vector3d bias(0.02, -0.015, 0.0);
  AttitudeFilter f{AttitudeConfig{}};
  for (int i = 0; i < 100 * 120; ++i) f.update(0.01, stillAccel(q), bias);
  const Eigen::Vector3d up_est = f.quaternion().conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up_true = q.conjugate() * Eigen::Vector3d::UnitZ();
  EXPECT_LT(std::acos(std::min(1.0, up_est.dot(up_true))), 0.02 * kDeg);
  // The learned bias matches the true one in the components gravity observes (perpendicular
  // to the up direction in body axes).
  const Eigen::Vector3d err = f.gyroBias() - bias;
  EXPECT_LT((err - err.dot(up_true) * up_true).norm(), 1e-4);
}

TEST(AttitudeFilter, FollowsAGyroRotationWithoutLag) {
  // Roll from 0 to 45 degrees in 1 s; the accelerometer agrees at every instant.
  AttitudeFilter f{AttitudeConfig{}};
  for (int i = 0; i < 50; ++i) f.update(0.01, Eigen::Vector3d(0, 0, kG), Eigen::Vector3d::Zero());
  const double rate = 45 * kDeg;
  for (int i = 1; i <= 100; ++i) {
    const Eigen::Quaterniond q = quaternionFromEuler(rate * i * 0.01, 0.0, 0.0);
    f.update(0.01, stillAccel(q), Eigen::Vector3d(rate, 0, 0));
  }
  EXPECT_NEAR(f.roll(), 45 * kDeg, 0.1 * kDeg);
  EXPECT_NEAR(f.pitch(), 0.0, 0.1 * kDeg);
}

TEST(AttitudeFilter, RejectsAccelerometerFarFromGravity) {
  AttitudeConfig c;          // accel_tolerance 3 m/s^2
  c.reference_window = 0.0;  // each sample's own |f| (the window's mean: below)
  AttitudeFilter f{c};
  for (int i = 0; i < 50; ++i) f.update(0.01, Eigen::Vector3d(0, 0, kG), Eigen::Vector3d::Zero());
  f.update(0.01, Eigen::Vector3d(0, 0, kG), Eigen::Vector3d::Zero());
  EXPECT_NEAR(f.accelWeight(), 1.0, 1e-12);
  f.update(0.01, Eigen::Vector3d(0, 0, kG + 1.5), Eigen::Vector3d::Zero());
  EXPECT_NEAR(f.accelWeight(), 0.5, 1e-9);
  // A large sideways acceleration (|f| = 1.5 g) gets no weight: the tilt does not move.
  const double roll_before = f.roll();
  for (int i = 0; i < 100; ++i) {
    f.update(0.01, Eigen::Vector3d(0, 11.0, kG), Eigen::Vector3d::Zero());
  }
  EXPECT_DOUBLE_EQ(f.accelWeight(), 0.0);
  EXPECT_NEAR(f.roll(), roll_before, 1e-9);
}

TEST(AttitudeFilter, CrossoverSetsTheAccelerometerTimeScale) {
  // After a sudden 10-degree tilt seen only by the accelerometer, a faster crossover converges
  // sooner: after 2 s the 0.5 Hz filter has settled (time constant ~0.1 s), the 0.05 Hz one has
  // not (first-order part alone: 10 deg * exp(-kp t) = 10 * exp(-0.44 * 2) = 4 deg).
  auto errorAfter = [](double fc) {
    AttitudeConfig c;
    c.crossover_hz = fc;
    c.innovation_floor = 1.0;  // the crossover alone (the gate would take the step for motion)
    c.reference_window = 0.0;  // (the window would spread the step over 2 s)
    AttitudeFilter f{c};
    for (int i = 0; i < 50; ++i) {
      f.update(0.01, Eigen::Vector3d(0, 0, kG), Eigen::Vector3d::Zero());
    }
    const Eigen::Quaterniond q = quaternionFromEuler(10 * kDeg, 0, 0);
    for (int i = 0; i < 200; ++i) f.update(0.01, stillAccel(q), Eigen::Vector3d::Zero());
    return std::abs(f.roll() - 10 * kDeg);
  };
  EXPECT_LT(errorAfter(0.5), 0.2 * kDeg);
  EXPECT_GT(errorAfter(0.05), 2 * kDeg);
}

TEST(AttitudeFilter, TheInnovationGateTakesAStartingWalkersAccelerationForMotion) {
  // Standing level, then a forward acceleration of 1 m/s^2 for 0.5 s without any rotation (a
  // gait initiation before the trunk moves): |f| grows by a^2 / 2g = 0.05 m/s^2 only, so the
  // |f| weight stays near 1. Without the gate the filter takes kp * dv / g = 0.89 * 0.5 / 9.81
  // = 0.045 rad (2.6 deg) of it as tilt; with it, the weight drops to its floor (|e| = 0.1 rad is
  // beyond innovation_tolerance), about a tenth of that.
  auto pitchErrorAfterPulse = [](double floor) {
    AttitudeConfig c;
    c.innovation_floor = floor;
    c.reference_window = 0.0;  // the gate on each sample (on the window's mean: below)
    AttitudeFilter f{c};
    for (int i = 0; i < 100; ++i)
      f.update(0.01, Eigen::Vector3d(0, 0, kG), Eigen::Vector3d::Zero());
    double worst = 0.0;
    for (int i = 0; i < 50; ++i) {
      f.update(0.01, Eigen::Vector3d(1.0, 0, kG), Eigen::Vector3d::Zero(), true);
      worst = std::max(worst, std::abs(f.pitch()));
    }
    return worst;
  };
  EXPECT_GT(pitchErrorAfterPulse(1.0), 1.5 * kDeg);
  EXPECT_LT(pitchErrorAfterPulse(0.1), 0.4 * kDeg);
}

TEST(AttitudeFilter, ALargeTiltErrorStillConvergesThroughTheGate) {
  // Initialised level, then held still at 10 degrees of roll: the gate holds the weight at its
  // floor until the error is below innovation_tolerance (about ln(0.17 / 0.05) / (0.1 kp) = 14 s),
  // then converges at the full rate.
  AttitudeFilter f{AttitudeConfig{}};
  for (int i = 0; i < 50; ++i) f.update(0.01, Eigen::Vector3d(0, 0, kG), Eigen::Vector3d::Zero());
  const Eigen::Quaterniond q = quaternionFromEuler(10 * kDeg, 0, 0);
  for (int i = 0; i < 200; ++i) f.update(0.01, stillAccel(q), Eigen::Vector3d::Zero());
  EXPECT_GT(std::abs(f.roll() - 10 * kDeg), 5 * kDeg);  // slow at first
  for (int i = 0; i < 4000; ++i) f.update(0.01, stillAccel(q), Eigen::Vector3d::Zero());
  EXPECT_LT(std::abs(f.roll() - 10 * kDeg), 0.2 * kDeg);
}

// A walker's pelvis without rotation: forward acceleration A sin(w t) (the speed's swing within a
// step) plus a heel strike at every step end, a push up of peak P with the braking 0.5 P along,
// both P (1 - u^2) exp(-u^2 / 2), u = (t - t_contact) / 0.025 s: zero net change of velocity.
// Returns the worst and the mean pitch error over the last `measure` seconds of `duration`.
struct PitchError {
  double worst = 0.0, mean = 0.0;
};
PitchError walkWithoutRotation(const AttitudeConfig& c, double duration, double measure) {
  const double a = 3.0, freq = 1.8, w = 2 * M_PI * freq, peak = 4.0, width = 0.025;
  AttitudeFilter f{c};
  for (int i = 0; i < 100; ++i) f.update(0.01, Eigen::Vector3d(0, 0, kG), Eigen::Vector3d::Zero());
  PitchError r;
  int n = 0;
  for (int i = 1; i <= static_cast<int>(duration * 100); ++i) {
    const double t = 0.01 * i;
    const double contact = std::round(t * freq) / freq;
    const double u = (t - contact) / width;
    const double impulse = peak * (1.0 - u * u) * std::exp(-0.5 * u * u);
    const Eigen::Vector3d accel(a * std::sin(w * t) - 0.5 * impulse, 0.0, kG + impulse);
    f.update(0.01, accel, Eigen::Vector3d::Zero(), false);
    if (t > duration - measure) {
      r.worst = std::max(r.worst, std::abs(f.pitch()));
      r.mean += f.pitch();
      ++n;
    }
  }
  r.mean /= n;
  return r;
}

TEST(AttitudeFilter, TheReferenceWindowAveragesTheStepCycleOut) {
  // The window's mean acceleration is (v(t) - v(t - W)) / W: the speed swings by A / w around
  // its mean and the heel strike leaves the velocity unchanged (its velocity excursion is below
  // 0.5 P * 0.025 s * 1.3 = 0.07 m/s), so the reference leans by at most
  // (2 A / w + 2 * 0.07) / (W g) = 0.034 rad, at the step frequency and its harmonics. The filter
  // passes at most kp / w of that (0.89 / 11.3), 0.15 degrees. Each sample on its own, the
  // weight (|f| and the gate) is smallest at the heel strike's push, where the braking is: the
  // weighted mean of the forward acceleration is not zero and becomes a steady tilt.
  AttitudeConfig c;
  const double kp = 2.0 * c.damping * 2.0 * M_PI * c.crossover_hz;
  const double lean = (2.0 * 3.0 / (2 * M_PI * 1.8) + 2.0 * 0.07) / (c.reference_window * kG);
  const double bound = lean * kp / (2 * M_PI * 1.8);
  const PitchError windowed = walkWithoutRotation(c, 60.0, 30.0);
  EXPECT_LT(windowed.worst, bound);
  c.reference_window = 0.0;
  const PitchError per_sample = walkWithoutRotation(c, 60.0, 30.0);
  EXPECT_GT(std::abs(per_sample.mean), 2.0 * bound);  // a steady error, not an oscillation
}

TEST(AttitudeFilter, ATurnOrAStartWithinTheWindowHoldsTheCorrection) {
  // Level, walking at 1.2 m/s, then a 90-degree turn at 1.5 rad/s: the centripetal
  // acceleration v r = 1.8 m/s^2 (body +y, to the left) is real and lasts 1 s, a lean of
  // 0.18 rad; the window's mean carries it for W seconds after. With the turn gate the weight is
  // zero once the window holds reference_turn_tolerance of turn (0.2 s into the turn) and until
  // the turn has left it, so the roll error stays below kp times the lean accumulated before:
  // 0.89 * 0.18 * 0.2 s / 2 (a ramp) = 0.016 rad; without the gate it takes several times more.
  auto worstRoll = [](double turn_tolerance) {
    AttitudeConfig c;
    c.reference_turn_tolerance = turn_tolerance;
    AttitudeFilter f{c};
    for (int i = 0; i < 100; ++i) {
      f.update(0.01, Eigen::Vector3d(0, 0, kG), Eigen::Vector3d::Zero(), true);
    }
    // The start: weight zero for the window's length after `still` changes.
    f.update(0.01, Eigen::Vector3d(0, 0, kG), Eigen::Vector3d::Zero(), false);
    EXPECT_EQ(f.accelWeight(), 0.0);
    for (int i = 0; i < 300; ++i) {
      f.update(0.01, Eigen::Vector3d(0, 0, kG), Eigen::Vector3d::Zero(), false);
    }
    EXPECT_GT(f.accelWeight(), 0.9);
    const double rate = 1.5, v = 1.2;
    double worst = 0.0;
    for (int i = 0; i < 500; ++i) {
      const bool turning = i < 105;  // 1.05 s: 90 degrees
      const Eigen::Vector3d accel(0, turning ? v * rate : 0.0, kG);
      f.update(0.01, accel, Eigen::Vector3d(0, 0, turning ? rate : 0.0), false);
      worst = std::max(worst, std::abs(f.roll()));
    }
    return worst;
  };
  const double gated = worstRoll(AttitudeConfig{}.reference_turn_tolerance);
  EXPECT_LT(gated, 0.016);
  EXPECT_GT(worstRoll(6.3), 2.0 * gated);
}

TEST(AttitudeFilter, InvalidConfigNamesTheParameter) {
  AttitudeConfig c;
  c.damping = 0.0;
  try {
    AttitudeFilter f{c};
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("attitude.damping = 0"), std::string::npos) << e.what();
  }
}

TEST(Euler, RoundTrip) {
  const Eigen::Vector3d e(0.3, -0.7, 2.5);
  EXPECT_TRUE(eulerFromQuaternion(quaternionFromEuler(e.x(), e.y(), e.z())).isApprox(e, 1e-12));
}

}  // namespace
}  // namespace pdr_fusion
