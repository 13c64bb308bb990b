#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pdr_fusion/step_field.h"

namespace pdr_fusion {
namespace {

Eigen::Quaterniond randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

// The body-frame reading of a world field under a body-to-world rotation.
Eigen::Vector3d inBody(const Eigen::Quaterniond& q, const Eigen::Vector3d& world) {
  return q.conjugate() * world;
}

TEST(StepField, RecoversTheWorldDirectionWhateverTheBodyOrientation) {
  // A field of 50 uT at yaw 0.7 rad with a 60 degree dip, read by a body that tumbles.
  const double yaw = 0.7, dip = M_PI / 3;
  const Eigen::Vector3d m(50e-6 * std::cos(dip) * std::cos(yaw),
                          50e-6 * std::cos(dip) * std::sin(yaw), -50e-6 * std::sin(dip));
  std::mt19937 rng(3);
  StepField f;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Quaterniond q = randomRotation(rng);
    f.add(0.01 * i, q, inBody(q, m));
  }
  EXPECT_NEAR(f.yawBetween(0.0, 1.99), yaw, 1e-12);
  EXPECT_NEAR(f.yawBetween(0.5, 0.6), yaw, 1e-12);
}

TEST(StepField, IsTheCircularMeanOverTheHalfOpenInterval) {
  const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
  auto at = [](double a) { return Eigen::Vector3d(std::cos(a), std::sin(a), -1.0); };
  StepField f;
  // Samples at t = 0, 1, ..., 9 with yaw 0.1 t.
  for (int i = 0; i < 10; ++i) f.add(i, id, 3.0 * at(0.1 * i));
  // (2, 4] holds t = 3 and 4: the bisector of 0.3 and 0.4.
  EXPECT_NEAR(f.yawBetween(2.0, 4.0), 0.35, 1e-12);
  EXPECT_NEAR(f.yawBetween(2.5, 3.5), 0.3, 1e-12);
  // (-1, 9] is all ten: the mean of unit vectors at 0, 0.1, ..., 0.9 points at 0.45.
  EXPECT_NEAR(f.yawBetween(-1.0, 9.0), 0.45, 1e-12);
  // No sample inside, or an empty interval: NaN.
  EXPECT_TRUE(std::isnan(f.yawBetween(3.2, 3.8)));
  EXPECT_TRUE(std::isnan(f.yawBetween(4.0, 4.0)));
  EXPECT_TRUE(std::isnan(f.yawBetween(11.0, 12.0)));
  // Across +-pi: 170 and -170 degrees average to 180, not to 0.
  StepField g;
  g.add(0.0, id, at(170.0 * M_PI / 180));
  g.add(1.0, id, at(-170.0 * M_PI / 180));
  EXPECT_NEAR(std::abs(g.yawBetween(-1.0, 1.0)), M_PI, 1e-12);
  // A strong sample weighs as much as a weak one: only the direction counts.
  StepField h;
  h.add(0.0, id, 100.0 * at(0.0));
  h.add(1.0, id, 0.01 * at(0.5));
  EXPECT_NEAR(h.yawBetween(-1.0, 1.0), 0.25, 1e-12);
}

TEST(StepField, SkipsFieldsWithoutAHorizontalPartAndForgetsBeyondTheHorizon) {
  const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
  StepField f(10.0);
  f.add(0.0, id, Eigen::Vector3d(0, 0, -1));  // vertical: no direction
  f.add(0.5, id, Eigen::Vector3d(NAN, 0, 0));
  EXPECT_TRUE(std::isnan(f.yawBetween(-1.0, 1.0)));
  for (int i = 1; i <= 30; ++i) f.add(i, id, Eigen::Vector3d(0, 1, 0));
  // Kept: the last 10 s (t = 20 ... 30) and the sum at t = 19, the last one dropped.
  EXPECT_NEAR(f.yawBetween(19.0, 30.0), M_PI / 2, 1e-12);
  EXPECT_NEAR(f.yawBetween(19.5, 21.0), M_PI / 2, 1e-12);
  EXPECT_TRUE(std::isnan(f.yawBetween(15.0, 30.0)));  // its start is no longer known
  f.reset();
  EXPECT_TRUE(std::isnan(f.yawBetween(19.0, 30.0)));
  f.add(40.0, id, Eigen::Vector3d(-1, 0, 0));
  EXPECT_NEAR(f.yawBetween(0.0, 40.0), M_PI, 1e-12);  // after a reset nothing came before
}

}  // namespace
}  // namespace pdr_fusion
