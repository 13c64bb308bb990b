#include <gtest/gtest.h>

#include "pdr_fusion/attitude_filter.h"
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

TEST(HeadingEstimator, LearnsTheBiasWhileStationaryAndThenHoldsHeading) {
  const Eigen::Vector3d bias(0.004, -0.003, 0.006);
  HeadingEstimator h{HeadingConfig{}};
  // Noise-free samples: the Kalman average converges as p / (p + r) with p0 = r = 1e-4:
  // after n samples the error is bias / (n + 1).
  for (int i = 0; i < 500; ++i) h.update(0.01, bias, 0.0, 0.0, true);
  EXPECT_LT((h.gyroBias() - bias).norm(), bias.norm() / 500);
  // Walking straight for 60 s with the same bias: no drift left.
  for (int i = 0; i < 6000; ++i) h.update(0.01, bias, 0.0, 0.0, false);
  EXPECT_NEAR(h.unwrappedYaw(), 0.0, 60 * bias.norm() / 500);
  // Without learning the same 60 s drift by 0.006 * 60 = 0.36 rad.
  HeadingEstimator raw{HeadingConfig{}};
  for (int i = 0; i < 6000; ++i) raw.update(0.01, bias, 0.0, 0.0, false);
  EXPECT_NEAR(raw.unwrappedYaw(), 0.36, 1e-6);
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

TEST(WrapAngle, Range) {
  EXPECT_NEAR(wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-3 * M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(0.5), 0.5, 1e-12);
}

}  // namespace
}  // namespace pdr_fusion
