#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pdr_fusion/attitude_filter.h"
#include "pdr_fusion/config_error.h"
#include "pdr_fusion/heading_estimator.h"

namespace pdr_fusion {
namespace {

TEST(HeadingEstimator, EulerKinematicsGiveTheTurnOfATiltedSensor) {
  // Sensor rolled 20 and pitched -30 degrees turning about the world vertical at 0.5 rad/s for
  // 2 s: the body rates spread over all axes; the yaw must change by exactly 1 rad. Gyro z
  // alone would give 0.5 * cos(20 deg) * cos(30 deg) * 2 = 0.81 rad.
  const double roll = 20 * M_PI / 180, pitch = -30 * M_PI / 180;
  HeadingEstimator h{HeadingConfig{}};
  for (int i = 0; i < 200; ++i) {
    const Eigen::Quaterniond q = quaternionFromEuler(roll, pitch, h.unwrappedYaw());
    const Eigen::Vector3d w_body = q.conjugate() * Eigen::Vector3d(0, 0, 0.5);
    h.update(0.01, w_body, roll, pitch, false);
  }
  EXPECT_NEAR(h.unwrappedYaw(), 1.0, 1e-9);
}

TEST(HeadingEstimator, TheLevelRowFormGivesTheSameHeadingAsSinesAndCosines) {
  // updateFromLevelRow takes the tilt as R21 = cos(pitch) sin(roll), R22 = cos(pitch) cos(roll):
  // the same yaw and variance as update() with the sines and cosines, through bias learning,
  // a turn and gimbal lock (held, counted).
  HeadingEstimator a{HeadingConfig{}}, b{HeadingConfig{}};
  const Eigen::Vector3d bias(0.004, -0.003, 0.006);
  for (int i = 0; i < 1200; ++i) {
    const double roll = 0.4 * std::sin(0.01 * i), pitch = i >= 1100 ? M_PI / 2 : -0.3;
    const double sr = std::sin(roll), cr = std::cos(roll), cp = std::cos(pitch);
    const double inv_cp = std::abs(cp) > 1e-3 ? 1.0 / cp : 0.0;
    const Eigen::Vector3d w =
        bias + (i >= 500 ? Eigen::Vector3d(0.1, -0.2, 0.5) : Eigen::Vector3d::Zero());
    const bool stationary = i < 500;
    a.update(0.01, w, sr, cr, cp, inv_cp, stationary);
    b.updateFromLevelRow(0.01, w, cp * sr, cp * cr, cp, inv_cp, stationary);
    ASSERT_NEAR(b.unwrappedYaw(), a.unwrappedYaw(), 1e-12) << i;
    ASSERT_NEAR(b.yawVariance(), a.yawVariance(), 1e-15) << i;
  }
  EXPECT_GT(std::abs(a.unwrappedYaw()), 1.0);  // it turned
  EXPECT_EQ(a.gimbalLockSamples(), 100u);
  EXPECT_EQ(b.gimbalLockSamples(), 100u);
  EXPECT_EQ(b.gyroBias(), a.gyroBias());
}

TEST(HeadingEstimator, LearnsTheBiasWhileStationaryAndThenHoldsHeading) {
  const Eigen::Vector3d bias(0.004, -0.003, 0.006);
  HeadingEstimator h{HeadingConfig{}};
  // Noise-free samples: the Kalman average converges as p / (p + r) with p0 = r = 1e-4:
  // after n samples the error is bias / (n + 1). Of 7 s, the last bias_confirm_time (2 s) is
  // still provisional: n = 500 (give or take one, by the rounding of the summed time steps).
  for (int i = 0; i < 700; ++i) h.update(0.01, bias, 0.0, 0.0, true);
  EXPECT_LT((h.gyroBias() - bias).norm(), bias.norm() / 495);
  EXPECT_GT((h.gyroBias() - bias).norm(), bias.norm() / 505);
  // Walking straight for 60 s with the same bias: no drift left.
  for (int i = 0; i < 6000; ++i) h.update(0.01, bias, 0.0, 0.0, false);
  EXPECT_NEAR(h.unwrappedYaw(), 0.0, 60 * bias.norm() / 500);
  // Without learning the same 60 s drift by 0.006 * 60 = 0.36 rad.
  HeadingEstimator raw{HeadingConfig{}};
  for (int i = 0; i < 6000; ++i) raw.update(0.01, bias, 0.0, 0.0, false);
  EXPECT_NEAR(raw.unwrappedYaw(), 0.36, 1e-6);
}

TEST(HeadingEstimator, AMotionStartReportedLateIsNeitherLearnedNorLost) {
  // 4 s still, then a slow turn at 0.03 rad/s (below bias_rate_threshold) that the caller
  // reports as motion only 0.5 s late, as a motion detector's window does.
  const Eigen::Vector3d bias(0.002, 0.0, 0.003), turn(0.0, 0.0, 0.03);
  auto run = [&](HeadingEstimator& h) {
    for (int i = 0; i < 400; ++i) h.update(0.01, bias, 0.0, 0.0, true);
    for (int i = 0; i < 50; ++i) h.update(0.01, bias + turn, 0.0, 0.0, true);
    for (int i = 0; i < 200; ++i) h.update(0.01, bias + turn, 0.0, 0.0, false);
  };
  HeadingEstimator h{HeadingConfig{}};
  run(h);
  // 200 still samples used (the last 2 s were provisional): bias error bias / 201; the turn's
  // 50 reported late are dropped.
  EXPECT_LT((h.gyroBias() - bias).norm(), bias.norm() / 195);
  // The whole turn is in the yaw: 0.03 rad/s for 2.5 s, less the bias error's share (the
  // rolled-back samples carry the estimate of their time, bias / (k + 1) after k samples: at most
  // 0.01 s * 0.003 rad/s * sum 1 / (k + 1) over 450 samples = 2e-4 rad).
  EXPECT_NEAR(h.unwrappedYaw(), 0.075, 3e-4);
  // Learning at once (bias_confirm_time 0) takes the start of the turn for bias: after 400
  // samples a further 50 pull it by about 50 / 451 of the 0.03 rad/s, and the yaw loses it.
  HeadingConfig at_once;
  at_once.bias_confirm_time = 0.0;
  HeadingEstimator g{at_once};
  run(g);
  EXPECT_GT(g.gyroBias().z() - bias.z(), 0.0025);
  EXPECT_LT(g.unwrappedYaw(), 0.075 - 0.01);
}

TEST(HeadingEstimator, ASlowTurnIsNotTakenForBias) {
  HeadingEstimator h{HeadingConfig{}};  // bias_rate_threshold 0.05 rad/s
  for (int i = 0; i < 1000; ++i) h.update(0.01, Eigen::Vector3d(0, 0, 0.1), 0.0, 0.0, true);
  EXPECT_FALSE(h.learning());
  EXPECT_NEAR(h.gyroBias().norm(), 0.0, 1e-12);
  EXPECT_NEAR(h.unwrappedYaw(), 1.0, 1e-9);
}

TEST(HeadingEstimator, VarianceGrowsWithTimeAndBiasUncertainty) {
  HeadingConfig small, large;
  small.initial_bias_sigma = 0.001;
  large.initial_bias_sigma = 0.01;
  HeadingEstimator a{small}, b{large};
  double prev = 0.0;
  for (int i = 0; i < 1000; ++i) {
    a.update(0.01, Eigen::Vector3d::Zero(), 0, 0, false);
    b.update(0.01, Eigen::Vector3d::Zero(), 0, 0, false);
    EXPECT_GT(a.yawVariance(), prev);
    prev = a.yawVariance();
  }
  // 10 s: bias term (sigma_b t)^2 = (0.01 * 10)^2 = 0.01 dominates the random walk 4e-5.
  EXPECT_NEAR(b.yawVariance(), 0.01 + 0.002 * 0.002 * 10, 1e-4);
  EXPECT_GT(b.yawVariance(), 10 * a.yawVariance());
}

TEST(HeadingEstimator, MagnetometerAidingIsOffByDefaultAndRejectsDisturbances) {
  // Field pointing north (+y) and down, sensor level, estimator starts at yaw 0.3 rad while the
  // device truly faces east (yaw 0).
  const Eigen::Vector3d m_world(0.0, 0.2, -0.4);
  HeadingConfig c;
  c.initial_yaw = 0.3;
  HeadingEstimator off{c};
  EXPECT_FALSE(off.updateMagnetometer(0.01, m_world, 0, 0));
  c.use_magnetometer = true;
  c.mag_gain = 1.0;
  HeadingEstimator on{c};
  for (int i = 0; i < 1000; ++i) on.updateMagnetometer(0.01, m_world, 0, 0);
  EXPECT_NEAR(on.yaw(), 0.0, 1e-3);
  // A field twice as strong (a steel door) is rejected.
  EXPECT_FALSE(on.updateMagnetometer(0.01, 2.0 * m_world, 0, 0));
  EXPECT_EQ(on.magRejected(), 1u);
}

TEST(HeadingEstimator, MagInitialYawStartsAtTheMagneticHeading) {
  // Level sensor facing north-east (yaw pi/4): the field (north, down) reads in the body frame
  // as Rz(-pi/4) (0, 0.2, -0.4). The first accepted sample sets the yaw there; with mag_gain 0
  // the field is not used afterwards and the gyro carries the yaw on.
  const double a = M_PI / 4.0;
  const Eigen::Vector3d m_body(0.2 * std::sin(a), 0.2 * std::cos(a), -0.4);
  HeadingConfig c;
  c.use_magnetometer = true;
  c.mag_initial_yaw = true;
  c.mag_gain = 0.0;
  HeadingEstimator h{c};
  EXPECT_FALSE(h.magAligned());
  EXPECT_TRUE(h.updateMagnetometer(0.01, m_body, 0, 0));
  EXPECT_TRUE(h.magAligned());
  EXPECT_NEAR(h.yaw(), a, 1e-12);
  // A turn of 0.5 rad at 0.5 rad/s; the field (now read at the old yaw) does not pull it back.
  for (int i = 0; i < 100; ++i) {
    h.update(0.01, Eigen::Vector3d(0, 0, 0.5), 0.0, 0.0, false);
    h.updateMagnetometer(0.01, m_body, 0, 0);
  }
  EXPECT_NEAR(h.yaw(), a + 0.5, 1e-9);
  // reset() aligns again at the next sample.
  h.reset();
  EXPECT_FALSE(h.magAligned());
  h.updateMagnetometer(0.01, m_body, 0, 0);
  EXPECT_NEAR(h.yaw(), a, 1e-12);
  // It needs the magnetometer switched on.
  c.use_magnetometer = false;
  EXPECT_THROW(HeadingEstimator{c}, ConfigError);
}

TEST(WrapAngle, Range) {
  EXPECT_NEAR(wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-3 * M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(0.5), 0.5, 1e-12);
}

TEST(WrapAngle, OneTurnShortcutGivesTheGeneralResultBitForBit) {
  // wrapAngle handles angles up to 2 pi outside [-pi, pi) without floor(); the result must be
  // exactly the general path's (wrapAngleSlow, which wrapAngle used for every angle outside the
  // range before), also at the ends of the ranges, and always in [-pi, pi) and a whole number
  // of turns from a.
  std::vector<double> angles = {M_PI, -M_PI, 2 * M_PI, -2 * M_PI, 3 * M_PI, -3 * M_PI};
  for (double a : {M_PI, -M_PI, 2 * M_PI, -2 * M_PI}) {
    angles.push_back(std::nextafter(a, 0.0));
    angles.push_back(std::nextafter(a, 2 * a));
  }
  for (int i = -2000; i <= 2000; ++i) angles.push_back(i * 0.0031);  // +-6.2 rad
  for (double a : angles) {
    const double w = wrapAngle(a);
    if (!(a >= -M_PI && a < M_PI)) {
      EXPECT_EQ(w, wrapAngleSlow(a)) << a;
    }
    EXPECT_GE(w, -M_PI) << a;
    EXPECT_LT(w, M_PI) << a;
    const double turns = (a - w) / (2 * M_PI);
    EXPECT_NEAR(turns, std::round(turns), 1e-12) << a;
  }
}

}  // namespace
}  // namespace pdr_fusion
