// The pipeline's running hard-iron estimate (heading.mag_hard_iron running) on a simulated phone
// walk (pdr_sim, handheld, ideal sensors but the earth's field) whose magnetometer carries a
// known offset, through the offline runner (the attitude node's and the step node's
// FusionPipeline, as live): the steps' field direction against the walking direction must be the
// clean walk's once the estimate is known, the estimate the offset (x and y: a flat phone does
// not excite z), and the magnetic start heading read uncorrected (default) or after the estimate
// (wait). Without the option the field direction is tens of degrees off.
#include <gtest/gtest.h>

#include <cmath>

#include "pdr_localization/offline/offline_runner.h"
#include "pdr_localization/offline/survey_pipeline.h"
#include "simulated_phone_walk.h"

namespace pdr_localization {
namespace {

const Eigen::Vector3d kOffset(13e-6, -27e-6, 8e-6);  // [T] the phone's own field

std::vector<pdr_fusion::ImuSample> walkSamples(const Eigen::Vector3d& offset) {
  return simulatedPhoneWalk(offset, 2);  // twice round: four turns a lap
}

struct WalkRun {
  std::vector<StepInput> steps;
  std::vector<double> begins;  // [s] each step's start, t - period
  double known_at = NAN;       // [s] the first sample the step stage's estimate was known at
  double aligned_at = NAN;     // [s] the first sample the attitude stage's heading was aligned at
  Eigen::Vector3d attitude_offset, step_offset;
  int attitude_directions = 0;
};

WalkRun run(const offline::OfflineConfig& config,
            const std::vector<pdr_fusion::ImuSample>& samples) {
  offline::OfflineRunner runner(config, nullptr);
  WalkRun r;
  runner.on_oriented = [&](const pdr_fusion::PipelineOutput& o) {
    if (std::isnan(r.known_at) && runner.stepStage().hardIron().known()) r.known_at = o.t;
    if (std::isnan(r.aligned_at) && runner.attitudeStage().heading().magAligned())
      r.aligned_at = o.t;
  };
  for (const pdr_fusion::ImuSample& s : samples) runner.addSample(s);
  runner.finish();
  for (const offline::OfflineStep& st : runner.steps()) {
    r.steps.push_back(st.filterInput());
    r.begins.push_back(st.t - st.period);
  }
  r.attitude_offset = runner.attitudeStage().hardIron().offset();
  r.step_offset = runner.stepStage().hardIron().offset();
  r.attitude_directions = runner.attitudeStage().hardIron().estimatedDirections();
  return r;
}

// The worst difference of the field's direction relative to the walking direction (frame free:
// the runs' start headings may differ) over the steps that began after `from` (a step across it
// has samples from before: uncorrected, or in the frame before the start heading).
double worstRelativeField(const WalkRun& a, const WalkRun& b, double from) {
  EXPECT_EQ(a.steps.size(), b.steps.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < std::min(a.steps.size(), b.steps.size()); ++k) {
    if (a.begins[k] <= from) continue;
    const double d = wrapAngle((a.steps[k].mag_yaw - a.steps[k].heading) -
                               (b.steps[k].mag_yaw - b.steps[k].heading));
    EXPECT_TRUE(std::isfinite(d)) << "step " << k;
    worst = std::max(worst, std::abs(d));
  }
  return worst;
}

offline::OfflineConfig config(pdr_fusion::MagHardIron mode, pdr_fusion::MagHardIronBefore before) {
  offline::OfflineConfig c = offline::surveyConfig(pdr_fusion::Placement::Handheld, "kim", 0.0);
  c.pipeline.heading.mag_hard_iron = mode;
  c.pipeline.heading.mag_hard_iron_before = before;
  return c;
}

const auto kNone = pdr_fusion::MagHardIron::None;
const auto kRunning = pdr_fusion::MagHardIron::Running;
const auto kUncorrected = pdr_fusion::MagHardIronBefore::Uncorrected;
const auto kWait = pdr_fusion::MagHardIronBefore::Wait;

TEST(RunningHardIronWalk, TheStepsFieldIsTheCleanWalksOnceTheOffsetIsKnown) {
  const WalkRun clean = run(config(kNone, kUncorrected), walkSamples(Eigen::Vector3d::Zero()));
  const auto samples = walkSamples(kOffset);
  const WalkRun plain = run(config(kNone, kUncorrected), samples);
  const WalkRun running = run(config(kRunning, kUncorrected), samples);
  ASSERT_GT(clean.steps.size(), 40u);
  ASSERT_TRUE(std::isfinite(running.known_at));
  const double t0 = clean.steps.front().t, t1 = clean.steps.back().t;
  const double before = worstRelativeField(plain, clean, running.known_at);
  const double after = worstRelativeField(running, clean, running.known_at);
  std::printf(
      "[ FIGURE ] simulated phone, two laps (%.0f s of steps), hard iron (%.0f, %.0f, %.0f) uT: "
      "running estimate known %.1f s after the first step, attitude stage (%.2f, %.2f, %.2f) "
      "uT, step stage (%.2f, %.2f, %.2f) uT; field against the walking direction after that, "
      "worst %.2f deg with the offset, %.2f deg with the running estimate\n",
      t1 - t0, kOffset.x() * 1e6, kOffset.y() * 1e6, kOffset.z() * 1e6, running.known_at - t0,
      running.attitude_offset.x() * 1e6, running.attitude_offset.y() * 1e6,
      running.attitude_offset.z() * 1e6, running.step_offset.x() * 1e6,
      running.step_offset.y() * 1e6, running.step_offset.z() * 1e6, before * 180 / M_PI,
      after * 180 / M_PI);
  // Known after the first lap's turns, well before the end.
  EXPECT_LT(running.known_at, t0 + 0.5 * (t1 - t0));
  EXPECT_GT(before, 10.0 * M_PI / 180.0);
  EXPECT_LT(after, 1.0 * M_PI / 180.0);
  for (const Eigen::Vector3d& h : {running.attitude_offset, running.step_offset}) {
    EXPECT_NEAR(h.x(), kOffset.x(), 0.5e-6);
    EXPECT_NEAR(h.y(), kOffset.y(), 0.5e-6);
  }
  // Held flat: z not excited, kept at 0 (but for what the sway tilts its direction by).
  EXPECT_EQ(running.attitude_directions, 2);
  EXPECT_LT(std::abs(running.attitude_offset.z()), 0.1e-6);
}

TEST(RunningHardIronWalk, TheStartHeadingIsReadUncorrectedOrWaitsForTheEstimate) {
  // Uncorrected (the default): the start heading is the plain run's, off by what the offset
  // turns the field (the steps' headings with it); wait: no field is read until the estimate is
  // known (no field on the steps before), then the heading is the clean walk's.
  const WalkRun clean = run(config(kNone, kUncorrected), walkSamples(Eigen::Vector3d::Zero()));
  const auto samples = walkSamples(kOffset);
  const WalkRun plain = run(config(kNone, kUncorrected), samples);
  const WalkRun uncorrected = run(config(kRunning, kUncorrected), samples);
  const WalkRun wait = run(config(kRunning, kWait), samples);
  ASSERT_EQ(wait.steps.size(), clean.steps.size());
  const double last = clean.steps.size() - 1;
  const auto headingError = [&](const WalkRun& r) {
    return std::abs(wrapAngle(r.steps[last].heading - clean.steps[last].heading));
  };
  std::printf(
      "[ FIGURE ] last step's heading against the clean walk's: offset uncorrected %.1f deg, "
      "running estimate with the start uncorrected %.1f deg, waiting %.2f deg (aligned %.1f s "
      "after the first step)\n",
      headingError(plain) * 180 / M_PI, headingError(uncorrected) * 180 / M_PI,
      headingError(wait) * 180 / M_PI, wait.aligned_at - clean.steps.front().t);
  EXPECT_EQ(headingError(uncorrected), headingError(plain));
  EXPECT_GT(headingError(plain), 10.0 * M_PI / 180.0);
  EXPECT_LT(headingError(wait), 1.0 * M_PI / 180.0);
  ASSERT_TRUE(std::isfinite(wait.aligned_at));
  EXPECT_GT(wait.aligned_at, clean.steps.front().t);
  for (const StepInput& st : wait.steps)
    if (st.t < wait.known_at) {
      EXPECT_TRUE(std::isnan(st.mag_yaw)) << st.t;
    }
  EXPECT_LT(worstRelativeField(wait, clean, wait.known_at), 1.0 * M_PI / 180.0);
}

TEST(RunningHardIronWalk, AKnownOffsetGivesTheCleanWalkFromTheStart) {
  // heading.mag_offset = the phone's offset: taken from every reading (mag_hard_iron none), the
  // steps' field and headings are the clean walk's from the first step, the start heading
  // included; as the running estimate's start, the same from the first step (no wait for the
  // turns), and the estimate stays at it (z too: the flat phone's turns do not see z, the
  // start's is kept). A start 4 uT off in x and y is pulled back towards the offset by the
  // turns: nearer it at the end than at the start.
  const WalkRun clean = run(config(kNone, kUncorrected), walkSamples(Eigen::Vector3d::Zero()));
  const auto samples = walkSamples(kOffset);
  auto known = config(kNone, kUncorrected);
  known.pipeline.heading.mag_offset = kOffset;
  auto started = config(kRunning, kUncorrected);
  started.pipeline.heading.mag_offset = kOffset;
  const WalkRun fixed = run(known, samples), running = run(started, samples);
  ASSERT_GT(clean.steps.size(), 40u);
  ASSERT_EQ(fixed.steps.size(), clean.steps.size());
  const double last = clean.steps.size() - 1;
  const double start = clean.steps.front().t - 1.0;
  const auto headingError = [&](const WalkRun& r) {
    return std::abs(wrapAngle(r.steps[last].heading - clean.steps[last].heading));
  };
  EXPECT_LT(worstRelativeField(fixed, clean, start), 1e-9);
  EXPECT_LT(headingError(fixed), 1e-9);
  EXPECT_LT(worstRelativeField(running, clean, start), 1.0 * M_PI / 180.0);
  EXPECT_LT(headingError(running), 1.0 * M_PI / 180.0);
  EXPECT_LE(running.known_at, clean.steps.front().t);
  EXPECT_LT((running.step_offset - kOffset).norm(), 0.5e-6);
  const Eigen::Vector3d off(4e-6, -4e-6, 0.0);
  started.pipeline.heading.mag_offset = kOffset + off;
  const WalkRun pulled = run(started, samples);
  const double end_error = (pulled.step_offset - kOffset).head<2>().norm();
  std::printf(
      "[ FIGURE ] simulated phone, known offset: field against the walking direction worst "
      "%.2g deg taken from every reading, %.2f deg as the running estimate's start; a start "
      "%.1f uT off ends %.2f uT off (prior_time %.0f s)\n",
      worstRelativeField(fixed, clean, start) * 180 / M_PI,
      worstRelativeField(running, clean, start) * 180 / M_PI, off.norm() * 1e6, end_error * 1e6,
      started.pipeline.heading.mag_hard_iron_running.prior_time);
  EXPECT_LT(end_error, 0.75 * off.norm());
}

TEST(RunningHardIronWalk, MagneticAidingAcceptsTheCorrectedField) {
  // With aiding (mag_gain 0.05), the heading's gates compare the field's norm and dip with a
  // reference: once the estimate is known it is the fitted world field's, so the corrected field
  // passes them (the uncorrected one's norm swings with the heading by the offset's share).
  auto c = config(kRunning, kUncorrected);
  c.pipeline.heading.mag_gain = 0.05;
  const auto samples = walkSamples(kOffset);
  offline::OfflineRunner runner(c, nullptr);
  double known_at = NAN;
  std::uint64_t accepted = 0, rejected = 0;  // at known_at
  runner.on_oriented = [&](const pdr_fusion::PipelineOutput& o) {
    const pdr_fusion::FusionPipeline& a = runner.attitudeStage();
    if (std::isnan(known_at) && a.hardIron().known()) {
      known_at = o.t;
      accepted = a.heading().magAccepted();
      rejected = a.heading().magRejected();
    }
  };
  for (const pdr_fusion::ImuSample& s : samples) runner.addSample(s);
  ASSERT_TRUE(std::isfinite(known_at));
  const pdr_fusion::HeadingEstimator& h = runner.attitudeStage().heading();
  const double before = static_cast<double>(rejected) / (accepted + rejected);
  const double after = static_cast<double>(h.magRejected() - rejected) /
                       (h.magAccepted() - accepted + h.magRejected() - rejected);
  std::printf(
      "[ FIGURE ] aiding's gates: %.0f %% of the field samples rejected before the estimate "
      "was known, %.1f %% after\n",
      100 * before, 100 * after);
  EXPECT_GT(before, 0.2);
  EXPECT_LT(after, 0.01);
}

}  // namespace
}  // namespace pdr_localization
