// offline::fitHardIron on a simulated phone walk (pdr_sim, handheld, ideal sensors but the
// earth's field) whose magnetometer carries a known hard-iron offset: the survey pipeline's
// orientation must give the offset back, and the steps' field direction with it removed must be
// the clean walk's. A wrong orientation convention (the field rotated by R^T instead of R) or
// the offset taken with the wrong sign fails here.
#include <gtest/gtest.h>

#include <cmath>

#include "pdr_localization/offline/survey_pipeline.h"
#include "simulated_phone_walk.h"

namespace pdr_localization {
namespace {

const Eigen::Vector3d kOffset(13e-6, -27e-6, 8e-6);  // [T] the phone's own field

std::vector<pdr_fusion::ImuSample> walkSamples(const Eigen::Vector3d& offset) {
  return simulatedPhoneWalk(offset);
}

double maxFieldYawDifference(const std::vector<StepInput>& a, const std::vector<StepInput>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    worst = std::max(worst, std::abs(wrapAngle(a[k].mag_yaw - b[k].mag_yaw)));
  return worst;
}

TEST(SurveyHardIron, TheWalksOwnOffsetIsFoundAndRemoved) {
  const offline::OfflineConfig config =
      offline::surveyConfig(pdr_fusion::Placement::Handheld, "kim", 0.0);
  const auto clean = walkSamples(Eigen::Vector3d::Zero());
  const auto offset = walkSamples(kOffset);
  Eigen::Vector3d h;
  ASSERT_TRUE(offline::fitHardIron(config, offset, &h));
  // Held flat, the phone turns about its z axis: x and y are seen (to 0.5 uT against 13-27 uT),
  // z joins the world field's vertical part.
  EXPECT_NEAR(h.x(), kOffset.x(), 0.5e-6);
  EXPECT_NEAR(h.y(), kOffset.y(), 0.5e-6);
  const auto steps_clean = offline::surveySteps(config, clean, nullptr);
  const auto steps_offset = offline::surveySteps(config, offset, nullptr);
  const auto steps_fixed =
      offline::surveySteps(config, offline::removeHardIron(offset, h), nullptr);
  ASSERT_GT(steps_clean.size(), 20u);
  const double before = maxFieldYawDifference(steps_offset, steps_clean);
  const double after = maxFieldYawDifference(steps_fixed, steps_clean);
  std::printf(
      "[ FIGURE ] simulated phone loop, hard iron (%.0f, %.0f, %.0f) uT: fitted (%.1f, "
      "%.1f, %.1f) uT; steps' field direction against the clean walk's, worst %.2f deg "
      "with the offset, %.2f deg removed\n",
      kOffset.x() * 1e6, kOffset.y() * 1e6, kOffset.z() * 1e6, h.x() * 1e6, h.y() * 1e6,
      h.z() * 1e6, before * 180 / M_PI, after * 180 / M_PI);
  EXPECT_GT(before, 10.0 * M_PI / 180.0);  // the offset is large against the earth's ~20 uT
  EXPECT_LT(after, 1.0 * M_PI / 180.0);
}

TEST(SurveyHardIron, AWalkTooShortGivesNoFit) {
  const offline::OfflineConfig config =
      offline::surveyConfig(pdr_fusion::Placement::Handheld, "kim", 0.0);
  auto samples = walkSamples(kOffset);
  samples.resize(50);
  Eigen::Vector3d h = Eigen::Vector3d::Constant(1.0);
  EXPECT_FALSE(offline::fitHardIron(config, samples, &h));
  EXPECT_EQ(h, Eigen::Vector3d::Constant(1.0));
}

}  // namespace
}  // namespace pdr_localization
