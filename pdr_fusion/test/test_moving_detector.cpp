#include <gtest/gtest.h>

#include <cmath>

#include "pdr_fusion/moving_detector.h"

namespace pdr_fusion {
namespace {

TEST(MovingDetector, StillIsBelowZeroWalkingAbove) {
  MovingDetector d{MovingDetectorConfig{}};
  // Still: a noise-free 1 g and no rotation: std 0, index -1.
  for (int i = 0; i < 200; ++i) {
    d.update(i * 0.01, Eigen::Vector3d(0, 0, 9.81), Eigen::Vector3d::Zero(), true);
  }
  EXPECT_DOUBLE_EQ(d.index(), -1.0);
  // Walking: |f| = g + 2 sin(2 pi 1.8 t): std = 2 / sqrt(2) = 1.41 m/s^2 -> index 1.41/0.3 - 1.
  for (int i = 200; i < 400; ++i) {
    const double t = i * 0.01;
    d.update(t, Eigen::Vector3d(0, 0, 9.81 + 2.0 * std::sin(2 * M_PI * 1.8 * t)),
             Eigen::Vector3d::Zero(), true);
  }
  EXPECT_NEAR(d.index(), std::sqrt(2.0) / 0.3 - 1.0, 0.3);
  EXPECT_TRUE(d.moving());
  // Stopping: one window later the index is back below zero.
  for (int i = 400; i < 520; ++i) {
    d.update(i * 0.01, Eigen::Vector3d(0, 0, 9.81), Eigen::Vector3d::Zero(), true);
  }
  EXPECT_FALSE(d.moving());
}

TEST(MovingDetector, GyroAloneMarksMotionUnlessAbsent) {
  MovingDetector with{MovingDetectorConfig{}}, without{MovingDetectorConfig{}};
  for (int i = 0; i < 200; ++i) {
    const double t = i * 0.01;
    const Eigen::Vector3d w(0, 0, 0.5 * std::sin(2 * M_PI * t));  // |w| std 0.21 rad/s
    with.update(t, Eigen::Vector3d(0, 0, 9.81), w, true);
    without.update(t, Eigen::Vector3d(0, 0, 9.81), w, false);
  }
  EXPECT_TRUE(with.moving());
  EXPECT_FALSE(without.moving());
}

}  // namespace
}  // namespace pdr_fusion
