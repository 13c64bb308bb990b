#include <gtest/gtest.h>

#include <algorithm>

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
  AttitudeFilter f{AttitudeConfig{}};  // accel_tolerance 3 m/s^2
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
