#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>

#include "calibration_synthetic.h"
#include "pdr_fusion/calibration/accel_calibration.h"

namespace pdr_fusion {
namespace calibration {
namespace {

using testing::kG;

constexpr double kNoise = 0.03;  // [m/s^2] per sample, a low-cost MEMS at 100 Hz (~3 mg)
constexpr int kHoldSamples = 300;

// Exact intervals at the poses' gravity directions, each the mean of kHoldSamples noisy samples.
std::vector<StaticInterval> poses(const std::vector<Eigen::Vector3d>& dirs,
                                  const SensorErrorModel& m, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<StaticInterval> out;
  double t = 0.0;
  for (const Eigen::Vector3d& d : dirs) {
    TriadSeries s;
    for (int i = 0; i < kHoldSamples; ++i, t += 0.01)
      s.push_back({t, m.distort(kG * d.normalized()) +
                          noise * Eigen::Vector3d(n01(rng), n01(rng), n01(rng))});
    out.push_back(summarizeInterval(s, 0, s.size()));
    t += 2.0;
  }
  return out;
}

Eigen::Matrix<double, 9, 1> params(const SensorErrorModel& m) {
  Eigen::Matrix<double, 9, 1> p;
  p << m.scale, m.bias, m.nonorthogonality;
  return p;
}

// Expected standard deviation of each parameter (order: scale, bias, angles) from the noise:
// the norm of an interval mean carries noise / sqrt(samples) (isotropic noise, radial part), and
// least squares propagates it through (J^T J)^-1, J by central differences of |correct(y)| - g.
Eigen::Matrix<double, 9, 1> expectedStddev(const std::vector<StaticInterval>& iv,
                                           const SensorErrorModel& truth, double noise) {
  const double sigma_mean = noise / std::sqrt(static_cast<double>(kHoldSamples));
  Eigen::MatrixXd jac(iv.size(), 9);
  for (int j = 0; j < 9; ++j) {
    auto at = [&](double h) {
      Eigen::Matrix<double, 9, 1> p = params(truth);
      p[j] += h;
      SensorErrorModel m;
      m.scale = p.segment<3>(0);
      m.bias = p.segment<3>(3);
      m.nonorthogonality = p.segment<3>(6);
      Eigen::VectorXd r(iv.size());
      for (std::size_t i = 0; i < iv.size(); ++i) r[i] = m.correct(iv[i].mean).norm();
      return r;
    };
    jac.col(j) = (at(1e-6) - at(-1e-6)) / 2e-6;
  }
  // Noise of |u| is sigma_mean / k in SI units; k ~ 1 here.
  const Eigen::MatrixXd cov = (jac.transpose() * jac).inverse() * sigma_mean * sigma_mean;
  return cov.diagonal().cwiseSqrt();
}

TEST(AccelCalibration, RecoversTable1WithinNoiseDerivedBounds) {
  const SensorErrorModel truth = testing::table1();
  const auto dirs = testing::sphereDirections(24);
  const auto iv = poses(dirs, truth, kNoise, 11);
  const auto fit = calibrateAccelerometer(iv, AccelCalibrationConfig{});
  ASSERT_TRUE(fit.ok()) << fit.error().message;
  const TriadCalibration& c = fit.value();
  const Eigen::Matrix<double, 9, 1> sd = expectedStddev(iv, truth, kNoise);
  const Eigen::Matrix<double, 9, 1> err = params(c.model) - params(truth);
  Eigen::Matrix<double, 9, 1> reported;
  reported << c.scale_stddev, c.bias_stddev, c.nonorthogonality_stddev;
  const char* names[] = {"kx", "ky", "kz", "bx", "by", "bz", "ax", "ay", "az"};
  for (int j = 0; j < 9; ++j) {
    // 5 sigma: a false alarm once in ~2 million per parameter.
    EXPECT_LT(std::abs(err[j]), 5.0 * sd[j]) << names[j];
    // The noise level itself allows the targets (scale 0.001, bias 0.005, angle 0.002).
    EXPECT_LT(5.0 * sd[j], j < 3 ? 0.001 : (j < 6 ? 0.005 : 0.002)) << names[j];
    // The reported stddev agrees with the one the noise implies.
    EXPECT_GT(reported[j], 0.5 * sd[j]) << names[j];
    EXPECT_LT(reported[j], 2.0 * sd[j]) << names[j];
    std::printf(
        "[ FIGURE ] accel %s true %.5f fitted %.5f error %.2e (expected sd %.1e, "
        "reported %.1e)\n",
        names[j], params(truth)[j], params(c.model)[j], err[j], sd[j], reported[j]);
  }
  EXPECT_EQ(c.intervals_used, dirs.size());
  EXPECT_EQ(c.before_reference, "identity");
  // Post-calibration norm errors on poses not used in the fit: below 0.3% of g (paper Fig. 4).
  const auto fresh = poses(testing::sphereDirections(30), truth, kNoise, 12);
  double worst = 0.0, worst_before = 0.0;
  for (const StaticInterval& s : fresh) {
    worst = std::max(worst, std::abs(c.model.correct(s.mean).norm() - kG) / kG);
    worst_before = std::max(worst_before, std::abs(s.mean.norm() - kG) / kG);
  }
  EXPECT_LT(worst, 0.003);
  std::printf(
      "[ FIGURE ] accel Table 1: worst norm error %.3f%% of g before, %.4f%% after; "
      "residual rms %.2e -> %.2e m/s^2\n",
      100 * worst_before, 100 * worst, c.residual_rms_before, c.residual_rms_after);
  // The stated residual is the norm error of the stated model on the intervals.
  double ss = 0.0;
  for (const StaticInterval& s : iv) ss += std::pow(c.model.correct(s.mean).norm() - kG, 2);
  EXPECT_NEAR(c.residual_rms_after, std::sqrt(ss / iv.size()), 1e-12);
}

TEST(AccelCalibration, RawCountsAreMappedToSI) {
  // A 16-bit sensor: 3000 counts per g, offset 33000: the same Table 1 errors on top.
  SensorErrorModel truth = testing::table1();
  truth.scale *= 3000.0 / kG;
  truth.bias = Eigen::Vector3d(33000.0, 32800.0, 33100.0) + truth.bias * 3000.0 / kG;
  const auto iv = poses(testing::sphereDirections(20), truth, kNoise * 3000.0 / kG, 5);
  const auto fit = calibrateAccelerometer(iv, AccelCalibrationConfig{});
  ASSERT_TRUE(fit.ok()) << fit.error().message;
  const SensorErrorModel& m = fit.value().model;
  EXPECT_LT(((m.scale - truth.scale).array() / truth.scale.array()).abs().maxCoeff(), 1e-3);
  EXPECT_LT((m.bias - truth.bias).cwiseAbs().maxCoeff(), 0.005 * 3000.0 / kG);
  EXPECT_LT((m.nonorthogonality - truth.nonorthogonality).cwiseAbs().maxCoeff(), 0.002);
  EXPECT_EQ(fit.value().before_reference, "scale and bias only");
  EXPECT_LT(fit.value().residual_rms_after, fit.value().residual_rms_before);
}

TEST(AccelCalibration, RobustLossResistsPosesThatWereNotStill) {
  const SensorErrorModel truth = testing::table1();
  auto iv = poses(testing::sphereDirections(24), truth, kNoise, 21);
  // Three poses disturbed (a hand still touching the sensor): 0.15 m/s^2 extra, 50 times the
  // noise of an interval mean.
  iv[3].mean += Eigen::Vector3d(0.15, 0.0, 0.0);
  iv[10].mean += Eigen::Vector3d(0.0, -0.15, 0.0);
  iv[17].mean += Eigen::Vector3d(0.0, 0.0, 0.15);
  auto errorOf = [&](RobustLoss loss, double tuning) {
    AccelCalibrationConfig cfg;
    cfg.fit.loss = loss;
    cfg.fit.tuning = tuning;
    const auto fit = calibrateAccelerometer(iv, cfg);
    EXPECT_TRUE(fit.ok());
    const SensorErrorModel& m = fit.value().model;
    return std::max({(m.scale - truth.scale).cwiseAbs().maxCoeff() / 0.001,
                     (m.bias - truth.bias).cwiseAbs().maxCoeff() / 0.005,
                     (m.nonorthogonality - truth.nonorthogonality).cwiseAbs().maxCoeff() / 0.002});
  };
  const double plain = errorOf(RobustLoss::kNone, 0.0);
  const double huber = errorOf(RobustLoss::kHuber, 1.345);
  const double cauchy = errorOf(RobustLoss::kCauchy, 2.385);
  std::printf(
      "[ FIGURE ] accel with 3 disturbed poses: worst parameter error / target: "
      "least squares %.2f, Huber %.2f, Cauchy %.2f\n",
      plain, huber, cauchy);
  EXPECT_LT(huber, 1.0);
  EXPECT_LT(cauchy, 1.0);
  EXPECT_LT(cauchy, 0.5 * plain);
  // The disturbed poses end with low weights.
  AccelCalibrationConfig cfg;
  cfg.fit.loss = RobustLoss::kCauchy;
  cfg.fit.tuning = 2.385;
  const auto fit = calibrateAccelerometer(iv, cfg);
  ASSERT_TRUE(fit.ok());
  for (int k : {3, 10, 17}) EXPECT_LT(fit.value().per_interval[k].weight, 0.1) << k;
}

TEST(AccelCalibration, ProgressIsReportedAndTheCostFalls) {
  const auto iv = poses(testing::sphereDirections(20), testing::table1(), kNoise, 31);
  std::vector<FitProgress> seen;
  AccelCalibrationConfig cfg;
  cfg.fit.progress = [&](const FitProgress& p) { seen.push_back(p); };
  ASSERT_TRUE(calibrateAccelerometer(iv, cfg).ok());
  ASSERT_GE(seen.size(), 2u);
  EXPECT_EQ(seen.front().irls_round, 1);
  EXPECT_EQ(seen.front().iteration, 1);
  // Within the first round LM never accepts a step that raises the cost.
  for (std::size_t i = 1; i < seen.size() && seen[i].irls_round == 1; ++i)
    EXPECT_LE(seen[i].cost, seen[i - 1].cost * (1 + 1e-12)) << i;
}

TEST(AccelCalibration, OneOrientationIsRefusedPlainly) {
  const auto iv = poses(std::vector<Eigen::Vector3d>(12, Eigen::Vector3d::UnitZ()),
                        testing::table1(), kNoise, 1);
  const auto fit = calibrateAccelerometer(iv, AccelCalibrationConfig{});
  ASSERT_FALSE(fit.ok());
  EXPECT_EQ(fit.error().code, CalibrationErrorCode::kTooFewOrientations);
  EXPECT_EQ(fit.error().message.rfind("1 distinct orientation; need 9 spread over the sphere", 0),
            0u)
      << fit.error().message;
}

TEST(AccelCalibration, FiveOrientationsAreRefusedPlainly) {
  std::vector<Eigen::Vector3d> dirs;
  for (int rep = 0; rep < 3; ++rep)
    for (const Eigen::Vector3d& d :
         {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1),
          Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 0, -1)})
      dirs.push_back(d);
  const auto fit =
      calibrateAccelerometer(poses(dirs, testing::table1(), kNoise, 2), AccelCalibrationConfig{});
  ASSERT_FALSE(fit.ok());
  EXPECT_EQ(fit.error().code, CalibrationErrorCode::kTooFewOrientations);
  EXPECT_EQ(fit.error().message.rfind("5 distinct orientations; need 9 spread over the sphere", 0),
            0u)
      << fit.error().message;
}

TEST(AccelCalibration, PosesOnOneCircleHaveTooLittleSpread) {
  // Twelve poses all tilted 45 degrees from up: one circle of the sphere.
  std::vector<Eigen::Vector3d> dirs;
  for (int i = 0; i < 12; ++i)
    dirs.emplace_back(std::cos(i * M_PI / 6), std::sin(i * M_PI / 6), 1.0);
  const auto fit =
      calibrateAccelerometer(poses(dirs, testing::table1(), kNoise, 3), AccelCalibrationConfig{});
  ASSERT_FALSE(fit.ok());
  EXPECT_EQ(fit.error().code, CalibrationErrorCode::kPoorSpread) << fit.error().message;
  // Whereas the same number of spread poses passes the check.
  EXPECT_LT(accelSpreadCondition(testing::sphereDirections(12)), 100.0);
}

TEST(AccelCalibration, TooFewIntervalsAndTooFewSamples) {
  auto fit = calibrateAccelerometer(
      poses(testing::sphereDirections(7), testing::table1(), kNoise, 4), AccelCalibrationConfig{});
  ASSERT_FALSE(fit.ok());
  EXPECT_EQ(fit.error().code, CalibrationErrorCode::kTooFewIntervals);
  EXPECT_NE(fit.error().message.find("7 usable static intervals; need 9"), std::string::npos)
      << fit.error().message;
  auto iv = poses(testing::sphereDirections(12), testing::table1(), kNoise, 5);
  for (StaticInterval& s : iv) s.end = s.begin + 5;  // five samples each
  fit = calibrateAccelerometer(iv, AccelCalibrationConfig{});
  ASSERT_FALSE(fit.ok());
  EXPECT_EQ(fit.error().code, CalibrationErrorCode::kTooFewSamples) << fit.error().message;
}

TEST(AccelCalibration, NaNAndSaturationGiveTheirErrors) {
  auto iv = poses(testing::sphereDirections(12), testing::table1(), kNoise, 6);
  iv[4].mean.x() = std::nan("");
  auto fit = calibrateAccelerometer(iv, AccelCalibrationConfig{});
  ASSERT_FALSE(fit.ok());
  EXPECT_EQ(fit.error().code, CalibrationErrorCode::kNonFinite);
  EXPECT_NE(fit.error().message.find("interval 4"), std::string::npos) << fit.error().message;

  // A +-1 g range: every pose with an axis near vertical clips.
  iv = poses(testing::sphereDirections(12), testing::table1(), kNoise, 7);
  AccelCalibrationConfig cfg;
  cfg.saturation_high = 0.8 * kG;
  cfg.saturation_low = -0.8 * kG;
  fit = calibrateAccelerometer(iv, cfg);
  ASSERT_FALSE(fit.ok());
  EXPECT_EQ(fit.error().code, CalibrationErrorCode::kSaturated) << fit.error().message;
  EXPECT_NE(fit.error().message.find("saturated"), std::string::npos);
}

TEST(AccelCalibration, FromRecordingWithDetection) {
  const auto rec = testing::multiPoseRecording(testing::sphereDirections(15), testing::table1(),
                                               testing::table2(), kNoise, 0.003, 8);
  StaticDetectorConfig dc;
  dc.initial_still_duration = 10.0;
  StaticDetection det;
  const auto fit =
      calibrateAccelerometerFromRecording(rec.accel, dc, AccelCalibrationConfig{}, &det);
  ASSERT_TRUE(fit.ok()) << fit.error().message;
  EXPECT_EQ(det.intervals.size(), 15u);
  const SensorErrorModel& m = fit.value().model;
  const SensorErrorModel t = testing::table1();
  EXPECT_LT((m.scale - t.scale).cwiseAbs().maxCoeff(), 0.001);
  EXPECT_LT((m.bias - t.bias).cwiseAbs().maxCoeff(), 0.005);
  EXPECT_LT((m.nonorthogonality - t.nonorthogonality).cwiseAbs().maxCoeff(), 0.002);
  // NaN in the recording is an error naming the sample.
  auto bad = rec.accel;
  bad[500].y.z() = std::nan("");
  const auto nan_fit = calibrateAccelerometerFromRecording(bad, dc, AccelCalibrationConfig{});
  ASSERT_FALSE(nan_fit.ok());
  EXPECT_EQ(nan_fit.error().code, CalibrationErrorCode::kNonFinite);
}

}  // namespace
}  // namespace calibration
}  // namespace pdr_fusion
