// HardIronFit against fields synthesised from a known offset and world field.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pdr_fusion/hard_iron.h"

namespace pdr_fusion {
namespace {

const Eigen::Vector3d kWorld(0.0, 22.0, -41.0);   // uT: a mid-latitude field, north and down
const Eigen::Vector3d kOffset(13.0, -27.0, 8.0);  // uT: the device's own

Eigen::Vector3d measured(const Eigen::Quaterniond& q) {
  return q.conjugate() * kWorld + kOffset;  // m = R^T B + h
}

TEST(HardIronFit, RecoversOffsetAndFieldFromRotationsAboutEveryAxis) {
  HardIronFit fit;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
    fit.add(q, measured(q));
  }
  Eigen::Vector3d h, b;
  ASSERT_TRUE(fit.solve(&h, &b));
  EXPECT_LT((h - kOffset).norm(), 1e-3);
  EXPECT_LT((b - kWorld).norm(), 1e-3);
}

TEST(HardIronFit, APhoneHeldFlatLeavesTheVerticalOffsetInTheField) {
  // Turned about z only (a walk with the phone flat in front): h_x, h_y are seen; h_z adds to the
  // field's vertical part and cannot be told from it: the ridge keeps it at 0.
  HardIronFit fit;
  for (int i = 0; i < 400; ++i) {
    const double yaw = 2.0 * M_PI * i / 400.0;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    fit.add(q, measured(q));
  }
  Eigen::Vector3d h, b;
  ASSERT_TRUE(fit.solve(&h, &b));
  EXPECT_NEAR(h.x(), kOffset.x(), 1e-3);
  EXPECT_NEAR(h.y(), kOffset.y(), 1e-3);
  EXPECT_NEAR(h.z(), 0.0, 1e-3);
  EXPECT_NEAR(b.z(), kWorld.z() + kOffset.z(), 1e-3);
  EXPECT_NEAR(std::hypot(b.x(), b.y()), std::hypot(kWorld.x(), kWorld.y()), 1e-3);
}

TEST(HardIronFit, NoisyFieldAndSmallTiltsStillGiveTheHorizontalOffset) {
  // A walk's worth of samples: yaw over a few turns, tilts of a few degrees, 1 uT noise.
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0), tilt(0.0, 0.05);
  HardIronFit fit;
  for (int i = 0; i < 5000; ++i) {
    const double yaw = 6.0 * M_PI * i / 5000.0;
    const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitY());
    fit.add(q, measured(q) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  Eigen::Vector3d h, b;
  ASSERT_TRUE(fit.solve(&h, &b));
  EXPECT_NEAR(h.x(), kOffset.x(), 0.2);
  EXPECT_NEAR(h.y(), kOffset.y(), 0.2);
}

TEST(HardIronFit, TooFewSamplesGiveNoFit) {
  HardIronFit fit;
  for (std::size_t i = 0; i + 1 < HardIronFit::kMinSamples; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
    fit.add(q, measured(q));
  }
  Eigen::Vector3d h = Eigen::Vector3d::Constant(7.0), b;
  EXPECT_FALSE(fit.solve(&h, &b));
  EXPECT_EQ(h, Eigen::Vector3d::Constant(7.0));  // untouched
}

}  // namespace
}  // namespace pdr_fusion
