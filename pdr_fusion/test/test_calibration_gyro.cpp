#include <gtest/gtest.h>

#include <cstdio>

#include "calibration_synthetic.h"
#include "pdr_fusion/calibration/gyro_calibration.h"

namespace pdr_fusion {
namespace calibration {
namespace {

constexpr double kRate = 300.0 * M_PI / 180.0;  // the paper's table rate
constexpr double kGyroNoise = 0.003;            // [rad/s] per sample (0.17 deg/s)

std::vector<Eigen::Vector3d> turntableAxes() {
  // x, y, z and the three diagonals, each turned both ways: twelve rotations.
  std::vector<Eigen::Vector3d> a;
  for (double s : {1.0, -1.0}) {
    for (const Eigen::Vector3d& d :
         {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1),
          Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(0, 1, 1)})
      a.push_back(s * d.normalized());
  }
  return a;
}

TEST(GyroCalibration, BiasFromAStillInterval) {
  const SensorErrorModel truth = testing::table2();
  const TriadSeries rec = testing::turntableRecording(turntableAxes(), kRate, truth, kGyroNoise, 3);
  const auto b = estimateGyroBias(rec, 10.0);
  ASSERT_TRUE(b.ok()) << b.error().message;
  // 1000 samples: the mean carries noise / sqrt(1000) = 1e-4 rad/s; 5 sigma.
  const double sd = kGyroNoise / std::sqrt(1000.0);
  EXPECT_LT((b.value().bias - truth.bias).cwiseAbs().maxCoeff(), 5 * sd);
  EXPECT_NEAR(b.value().stddev.x(), sd, 0.2 * sd);
}

TEST(GyroCalibration, TurntableRecoversTable2) {
  const SensorErrorModel truth = testing::table2();
  const auto axes = turntableAxes();
  const TriadSeries rec = testing::turntableRecording(axes, kRate, truth, kGyroNoise, 4);
  std::vector<StaticInterval> segments;
  const auto fit = calibrateGyroTurntableFromRecording(rec, GyroTurntableConfig{}, &segments);
  ASSERT_TRUE(fit.ok()) << fit.error().message;
  EXPECT_EQ(segments.size(), axes.size());
  const SensorErrorModel& m = fit.value().model;
  // Bounds from the noise: bias from 1000 still samples (sd 1e-4 rad/s), the rate of a segment
  // from ~350 samples (sd 1.6e-4 rad/s, i.e. 3e-5 of the rate): scale and angle errors of a few
  // 1e-5; the targets (scale 0.001, bias 0.005, angles 0.002) hold with a wide margin and
  // 5-sigma bounds are: bias 5e-4, scale and angle 5e-4.
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(m.scale[a], truth.scale[a], 5e-4) << a;
    EXPECT_NEAR(m.bias[a], truth.bias[a], 5e-4) << a;
    EXPECT_NEAR(m.nonorthogonality[a], truth.nonorthogonality[a], 5e-4) << a;
    std::printf(
        "[ FIGURE ] gyro turntable axis %d: scale %.5f (true %.4f, sd %.1e) bias %.5f "
        "(true %.4f) angle %.5f (true %.4f, sd %.1e)\n",
        a, m.scale[a], truth.scale[a], fit.value().scale_stddev[a], m.bias[a], truth.bias[a],
        m.nonorthogonality[a], truth.nonorthogonality[a], fit.value().nonorthogonality_stddev[a]);
  }
  // Post-calibration rate error of every rotation below 0.2% of the rate (paper Fig. 6).
  double worst = 0.0, worst_before = 0.0;
  for (const IntervalResidual& r : fit.value().per_interval) {
    worst = std::max(worst, std::abs(r.error_after) / kRate);
    worst_before = std::max(worst_before, std::abs(r.error_before) / kRate);
  }
  EXPECT_LT(worst, 0.002);
  std::printf(
      "[ FIGURE ] gyro Table 2 on a 300 deg/s turntable: worst rate error %.2f%% before, "
      "%.4f%% after (%zu rotations)\n",
      100 * worst_before, 100 * worst, segments.size());
}

TEST(GyroCalibration, TurntableRefusesTooFewAxes) {
  const std::vector<Eigen::Vector3d> axes{Eigen::Vector3d(1, 0, 0),  Eigen::Vector3d(0, 1, 0),
                                          Eigen::Vector3d(0, 0, 1),  Eigen::Vector3d(-1, 0, 0),
                                          Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, -1)};
  const TriadSeries rec =
      testing::turntableRecording(axes, kRate, testing::table2(), kGyroNoise, 5);
  const auto fit = calibrateGyroTurntableFromRecording(rec, GyroTurntableConfig{});
  ASSERT_FALSE(fit.ok());
  // Six rotations but only three distinct axes (a turn and its reverse are one axis).
  EXPECT_EQ(fit.error().code, CalibrationErrorCode::kTooFewOrientations);
  EXPECT_EQ(fit.error().message.rfind("3 distinct rotation axes; need 6", 0), 0u)
      << fit.error().message;
  const TriadSeries few = testing::turntableRecording(
      std::vector<Eigen::Vector3d>{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}, kRate,
      testing::table2(), kGyroNoise, 6);
  const auto f2 = calibrateGyroTurntableFromRecording(few, GyroTurntableConfig{});
  ASSERT_FALSE(f2.ok());
  EXPECT_EQ(f2.error().code, CalibrationErrorCode::kTooFewIntervals);
  EXPECT_EQ(f2.error().message.rfind("2 constant-rate rotations found; need 6", 0), 0u)
      << f2.error().message;
}

TEST(GyroCalibration, IntegrationOfAConstantRateIsExact) {
  // 90 deg about z at a constant rate: gravity along x ends along -y in the body.
  TriadSeries g;
  for (int i = 0; i <= 100; ++i) g.push_back({i * 0.01, Eigen::Vector3d(0, 0, M_PI / 2)});
  const Eigen::Matrix3d r = integrateGyro(g, 0, g.size(), SensorErrorModel::identity());
  EXPECT_LT((r.transpose() * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
}

TEST(GyroCalibration, TurntableFreeRecoversTable2) {
  const SensorErrorModel acc_truth = testing::table1();
  const SensorErrorModel gyro_truth = testing::table2();
  const auto rec = testing::multiPoseRecording(testing::sphereDirections(30), acc_truth, gyro_truth,
                                               0.03, kGyroNoise, 9);
  StaticDetectorConfig dc;
  dc.initial_still_duration = 15.0;
  StaticDetection det;
  const auto acc =
      calibrateAccelerometerFromRecording(rec.accel, dc, AccelCalibrationConfig{}, &det);
  ASSERT_TRUE(acc.ok()) << acc.error().message;
  const auto bias = estimateGyroBias(rec.gyro, det.intervals.front());
  ASSERT_TRUE(bias.ok());
  const auto fit = calibrateGyroFromPoses(rec.gyro, rec.accel, det.intervals, acc.value().model,
                                          bias.value(), GyroPosesConfig{});
  ASSERT_TRUE(fit.ok()) << fit.error().message;
  const SensorErrorModel& m = fit.value().model;
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(m.scale[a], gyro_truth.scale[a], 0.001) << a;
    EXPECT_NEAR(m.bias[a], gyro_truth.bias[a], 0.005) << a;
    EXPECT_NEAR(m.nonorthogonality[a], gyro_truth.nonorthogonality[a], 0.002) << a;
    std::printf(
        "[ FIGURE ] gyro turntable-free axis %d: scale %.5f (true %.4f, sd %.1e) angle "
        "%.5f (true %.4f, sd %.1e)\n",
        a, m.scale[a], gyro_truth.scale[a], fit.value().scale_stddev[a], m.nonorthogonality[a],
        gyro_truth.nonorthogonality[a], fit.value().nonorthogonality_stddev[a]);
  }
  std::printf(
      "[ FIGURE ] gyro turntable-free: %zu pose pairs, gravity direction error rms %.4f "
      "deg before, %.4f deg after\n",
      fit.value().intervals_used, fit.value().residual_rms_before * 180 / M_PI,
      fit.value().residual_rms_after * 180 / M_PI);
  EXPECT_LT(fit.value().residual_rms_after, fit.value().residual_rms_before);
}

TEST(GyroCalibration, TurntableFreeRecoversAGyroFrameRotatedAgainstTheAccelerometer) {
  // The gyro chip is turned by rho against the accelerometer: correct(y) = C omega_body.
  const Eigen::Vector3d rho(0.02, -0.015, 0.01);
  const Eigen::Matrix3d c = Eigen::AngleAxisd(rho.norm(), rho.normalized()).toRotationMatrix();
  const SensorErrorModel gyro_truth = testing::table2();
  auto rec = testing::multiPoseRecording(testing::sphereDirections(30), testing::table1(),
                                         SensorErrorModel::identity(), 0.03, kGyroNoise, 12);
  for (TriadSample& s : rec.gyro) s.y = gyro_truth.distort(c * s.y);
  StaticDetectorConfig dc;
  dc.initial_still_duration = 15.0;
  StaticDetection det;
  const auto acc =
      calibrateAccelerometerFromRecording(rec.accel, dc, AccelCalibrationConfig{}, &det);
  ASSERT_TRUE(acc.ok()) << acc.error().message;
  const auto bias = estimateGyroBias(rec.gyro, det.intervals.front());
  ASSERT_TRUE(bias.ok());
  GyroPosesConfig cfg;
  const auto plain = calibrateGyroFromPoses(rec.gyro, rec.accel, det.intervals, acc.value().model,
                                            bias.value(), cfg);
  cfg.fit_frame_rotation = true;
  const auto fit = calibrateGyroFromPoses(rec.gyro, rec.accel, det.intervals, acc.value().model,
                                          bias.value(), cfg);
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  ASSERT_TRUE(fit.ok()) << fit.error().message;
  EXPECT_LT((fit.value().frame_rotation - rho).cwiseAbs().maxCoeff(), 0.002);
  EXPECT_LT((fit.value().model.scale - gyro_truth.scale).cwiseAbs().maxCoeff(), 0.001);
  EXPECT_LT(
      (fit.value().model.nonorthogonality - gyro_truth.nonorthogonality).cwiseAbs().maxCoeff(),
      0.002);
  std::printf(
      "[ FIGURE ] gyro frame rotated by [%.3f %.3f %.3f] rad: fitted [%.4f %.4f %.4f]; "
      "gravity direction error rms %.3f deg without the rotation, %.4f deg with it\n",
      rho.x(), rho.y(), rho.z(), fit.value().frame_rotation.x(), fit.value().frame_rotation.y(),
      fit.value().frame_rotation.z(), plain.value().residual_rms_after * 180 / M_PI,
      fit.value().residual_rms_after * 180 / M_PI);
  EXPECT_LT(fit.value().residual_rms_after, 0.5 * plain.value().residual_rms_after);
}

TEST(GyroCalibration, TurntableFreeLeavesOutSaturatedMoves) {
  const auto rec = testing::multiPoseRecording(testing::sphereDirections(12), testing::table1(),
                                               testing::table2(), 0.03, kGyroNoise, 13);
  StaticDetectorConfig dc;
  dc.initial_still_duration = 15.0;
  StaticDetection det;
  const auto acc =
      calibrateAccelerometerFromRecording(rec.accel, dc, AccelCalibrationConfig{}, &det);
  ASSERT_TRUE(acc.ok()) << acc.error().message;
  const auto bias = estimateGyroBias(rec.gyro, det.intervals.front());
  ASSERT_TRUE(bias.ok());
  // The peak rate of the moves is about 1-2 rad/s: a +-0.5 rad/s range clips every move.
  GyroPosesConfig cfg;
  cfg.saturation_low = -0.5;
  cfg.saturation_high = 0.5;
  auto fit = calibrateGyroFromPoses(rec.gyro, rec.accel, det.intervals, acc.value().model,
                                    bias.value(), cfg);
  ASSERT_FALSE(fit.ok());
  EXPECT_EQ(fit.error().code, CalibrationErrorCode::kSaturated) << fit.error().message;
  // A range the moves stay within changes nothing.
  cfg.saturation_low = -50.0;
  cfg.saturation_high = 50.0;
  fit = calibrateGyroFromPoses(rec.gyro, rec.accel, det.intervals, acc.value().model, bias.value(),
                               cfg);
  ASSERT_TRUE(fit.ok()) << fit.error().message;
  EXPECT_EQ(fit.value().intervals_rejected, 0u);
}

TEST(GyroCalibration, TurntableFreeRefusesMismatchedSeries) {
  const auto rec = testing::multiPoseRecording(testing::sphereDirections(9), testing::table1(),
                                               testing::table2(), 0.03, kGyroNoise, 10);
  TriadSeries shorter(rec.gyro.begin(), rec.gyro.end() - 5);
  GyroBiasEstimate b;
  const auto fit =
      calibrateGyroFromPoses(shorter, rec.accel, {}, testing::table1(), b, GyroPosesConfig{});
  ASSERT_FALSE(fit.ok());
  EXPECT_EQ(fit.error().code, CalibrationErrorCode::kMismatchedSeries);
}

}  // namespace
}  // namespace calibration
}  // namespace pdr_fusion
