#include <gtest/gtest.h>

#include "calibration_synthetic.h"
#include "pdr_fusion/calibration/static_detector.h"

namespace pdr_fusion {
namespace calibration {
namespace {

using testing::multiPoseRecording;
using testing::sphereDirections;

// True still periods of a recording: runs of samples whose attitude does not change.
std::vector<std::pair<std::size_t, std::size_t>> trueStill(const testing::Recording& r) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t i = 0;
  while (i + 1 < r.truth.size()) {
    std::size_t j = i;
    while (j + 1 < r.truth.size() && r.truth[j + 1].angularDistance(r.truth[i]) < 1e-12) ++j;
    if (j > i) out.emplace_back(i, j + 1);
    i = j + 1;
  }
  return out;
}

TEST(StaticDetector, FindsEveryPoseAndNothingElse) {
  const auto dirs = sphereDirections(12);
  const auto rec = multiPoseRecording(dirs, testing::table1(), testing::table2(), 0.03, 0.003, 1);
  StaticDetectorConfig cfg;
  cfg.initial_still_duration = 10.0;
  const auto det = detectStaticIntervals(rec.accel, cfg);
  ASSERT_TRUE(det.ok()) << det.error().message;
  const auto truth = trueStill(rec);
  // The still start and the first pose are one period.
  ASSERT_EQ(truth.size(), dirs.size());
  ASSERT_EQ(det.value().intervals.size(), truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const StaticInterval& s = det.value().intervals[k];
    // Inside the true still period, and covering most of it (a window edge lost at each end).
    EXPECT_GE(s.begin, truth[k].first) << k;
    EXPECT_LE(s.end, truth[k].second) << k;
    EXPECT_GT(static_cast<double>(s.size()), 0.7 * (truth[k].second - truth[k].first)) << k;
  }
}

TEST(StaticDetector, ThresholdAdaptsToTheSensorsUnits) {
  // The same motion read in "counts" (x 1000 plus an offset) is segmented identically.
  const auto rec = multiPoseRecording(sphereDirections(10), testing::table1(), testing::table2(),
                                      0.03, 0.003, 2);
  TriadSeries counts = rec.accel;
  for (TriadSample& s : counts) s.y = 1000.0 * s.y + Eigen::Vector3d::Constant(33000.0);
  StaticDetectorConfig cfg;
  cfg.initial_still_duration = 10.0;
  const auto a = detectStaticIntervals(rec.accel, cfg);
  const auto b = detectStaticIntervals(counts, cfg);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.value().intervals.size(), b.value().intervals.size());
  for (std::size_t k = 0; k < a.value().intervals.size(); ++k) {
    EXPECT_EQ(a.value().intervals[k].begin, b.value().intervals[k].begin);
    EXPECT_EQ(a.value().intervals[k].end, b.value().intervals[k].end);
  }
  EXPECT_NEAR(b.value().initial_variance / a.value().initial_variance, 1e6, 1e6 * 1e-6);
}

TEST(StaticDetector, NaNIsReportedWithItsSample) {
  auto rec =
      multiPoseRecording(sphereDirections(9), testing::table1(), testing::table2(), 0.03, 0.003, 3);
  rec.accel[1234].y.y() = std::nan("");
  const auto det = detectStaticIntervals(rec.accel, StaticDetectorConfig{});
  ASSERT_FALSE(det.ok());
  EXPECT_EQ(det.error().code, CalibrationErrorCode::kNonFinite);
  EXPECT_NE(det.error().message.find("sample 1234"), std::string::npos) << det.error().message;
  EXPECT_NE(det.error().message.find("non-finite y"), std::string::npos) << det.error().message;
}

TEST(StaticDetector, TooShortAndMovingStartAreRefused) {
  auto rec = multiPoseRecording(sphereDirections(9), testing::table1(), testing::table2(), 0.03,
                                0.003, 4, 100.0, 5.0);
  StaticDetectorConfig cfg;  // expects a 50 s still start
  cfg.initial_still_duration = 500.0;
  auto det = detectStaticIntervals(rec.accel, cfg);
  ASSERT_FALSE(det.ok());
  EXPECT_EQ(det.error().code, CalibrationErrorCode::kTooFewSamples);
  // A 20 s "still start" that contains the first moves.
  cfg.initial_still_duration = 20.0;
  det = detectStaticIntervals(rec.accel, cfg);
  ASSERT_FALSE(det.ok());
  EXPECT_EQ(det.error().code, CalibrationErrorCode::kNoStillStart) << det.error().message;
}

}  // namespace
}  // namespace calibration
}  // namespace pdr_fusion
