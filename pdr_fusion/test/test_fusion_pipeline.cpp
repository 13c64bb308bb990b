#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "pdr_fusion/config_error.h"
#include "pdr_fusion/fusion_pipeline.h"
#include "synthetic_walk.h"

namespace pdr_fusion {
namespace {

using test::makeWalk;
using test::WalkSpec;

struct WalkRun {
  int steps = 0;
  std::vector<StepEvent> events;
  std::vector<PipelineOutput> outs;
};

WalkRun runAll(FusionPipeline& p, const std::vector<ImuSample>& samples) {
  WalkRun r;
  for (const auto& s : samples) {
    auto o = p.process(s);
    if (!o) continue;
    for (const auto& e : o->steps) r.events.push_back(e);
    r.outs.push_back(*o);
  }
  r.steps = static_cast<int>(r.events.size());
  return r;
}

PipelineConfig configFor(const WalkSpec& s) {
  PipelineConfig c;
  // The walker's forward direction in body axes: the level frame's x axis seen from the body.
  c.forward_axis = s.mount.conjugate() * Eigen::Vector3d::UnitX();
  return c;
}

TEST(FusionPipeline, TiltedSensorWalkCountsStepsAndTracksTheUTurn) {
  WalkSpec s;
  s.turn_start = 9.0;
  s.gyro_bias = Eigen::Vector3d(0.003, -0.002, 0.004);
  // Learning needs stationary_hold (1 s) after the attitude's start, and a sample counts once
  // bias_confirm_time (2 s) old: a 5 s stand.
  s.stand = 5.0;
  int expected = 0;
  const auto samples = makeWalk(s, &expected);
  FusionPipeline p{configFor(s)};
  const WalkRun r = runAll(p, samples);
  EXPECT_NEAR(r.steps, expected, 1);
  // Bias learned during the stand.
  EXPECT_LT((p.heading().gyroBias() - s.mount * s.gyro_bias).norm(), 5e-4);
  // Walking heading before and after the turn.
  const StepEvent& first = r.events.at(3);
  const StepEvent& last = r.events.at(r.events.size() - 2);
  EXPECT_NEAR(first.heading, 0.0, 2 * M_PI / 180);
  EXPECT_NEAR(std::abs(wrapAngle(last.heading - first.heading)), M_PI, 3 * M_PI / 180);
  EXPECT_TRUE(last.heading_valid);
  // The tilt is the mounting tilt while walking (the accelerations are moderate).
  const PipelineOutput& o = r.outs.at(r.outs.size() / 3);
  const Eigen::Quaterniond q_true =
      Eigen::Quaterniond(
          Eigen::AngleAxisd(test::headingAt(s, o.t - s.stand), Eigen::Vector3d::UnitZ())) *
      s.mount;
  const Eigen::Vector3d up_err = (o.orientation.conjugate() * Eigen::Vector3d::UnitZ()) -
                                 (q_true.conjugate() * Eigen::Vector3d::UnitZ());
  EXPECT_LT(up_err.norm(), 1.5 * M_PI / 180);
  EXPECT_GT(o.orientation_covariance(2, 2), 0.0);
}

TEST(FusionPipeline, HandheldPlacementUsesTheDeviceYAxisForward) {
  WalkSpec s;
  // Phone flat, its y axis along the walking direction: body -> level is a yaw of -90 degrees.
  s.mount = quaternionFromEuler(0.0, 0.0, -M_PI / 2);
  int expected = 0;
  const auto samples = makeWalk(s, &expected);
  PipelineConfig c;
  c.placement = Placement::Handheld;
  FusionPipeline p{c};
  const WalkRun r = runAll(p, samples);
  EXPECT_NEAR(r.steps, expected, 1);
  // The estimator starts with the device x axis east (yaw 0), so the device y axis, forward,
  // points north: walking heading pi/2.
  EXPECT_NEAR(r.events.at(5).heading, M_PI / 2, 2 * M_PI / 180);
}

TEST(FusionPipeline, AccelerometerOnlyCountsStepsAndFlagsHeading) {
  WalkSpec s;
  int expected = 0;
  auto samples = makeWalk(s, &expected);
  for (auto& x : samples) x.gyro.reset();
  FusionPipeline p{configFor(s)};
  const WalkRun r = runAll(p, samples);
  EXPECT_NEAR(r.steps, expected, 1);
  for (const auto& e : r.events) EXPECT_FALSE(e.heading_valid);
}

TEST(FusionPipeline, NonFiniteSamplesAreSkippedAndCounted) {
  WalkSpec s;
  int expected = 0;
  auto samples = makeWalk(s, &expected);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 500; i < samples.size(); i += 97) samples[i].accel.x() = nan;
  samples[700].gyro->y() = std::numeric_limits<double>::infinity();
  samples[800].mag = Eigen::Vector3d(nan, 0, 0);
  FusionPipeline p{configFor(s)};
  const WalkRun r = runAll(p, samples);
  EXPECT_EQ(p.counters().non_finite, (samples.size() - 500 + 96) / 97 + 1);
  EXPECT_EQ(p.counters().non_finite_mag, 1u);
  EXPECT_NEAR(r.steps, expected, 1);
  for (const auto& o : r.outs) ASSERT_TRUE(o.orientation.coeffs().allFinite());
}

TEST(FusionPipeline, DuplicateStampsGapsAndBackwardTimeAreHandled) {
  WalkSpec s;
  s.walk = 10.0;
  auto samples = makeWalk(s);
  FusionPipeline p{configFor(s)};
  for (auto& x : samples) p.process(x);
  const auto steps_before = p.counters().steps;
  // Duplicate stamp: dropped, counted.
  EXPECT_FALSE(p.process(samples.back()).has_value());
  EXPECT_EQ(p.counters().zero_dt, 1u);
  // Gap of 5 s (beyond bridge_max_gap while standing): integrators reset, no jump, no step.
  ImuSample late = samples.back();
  late.t += 5.0;
  auto o = p.process(late);
  ASSERT_TRUE(o.has_value());
  EXPECT_EQ(p.counters().gaps, 1u);
  EXPECT_TRUE(o->steps.empty());
  EXPECT_NEAR(o->forward_velocity, 0.0, 1e-12);
  // Time going backwards (a bag looping): full reset, then the same walk gives the same count.
  for (auto& x : samples) p.process(x);
  EXPECT_EQ(p.counters().time_backwards, 1u);
  EXPECT_EQ(p.counters().steps, 2 * steps_before);
}

TEST(FusionPipeline, OrientedInputGivesTheSameSteps) {
  WalkSpec s;
  s.turn_start = 8.0;
  int expected = 0;
  const auto samples = makeWalk(s, &expected);
  FusionPipeline full{configFor(s)};
  PipelineConfig c2 = configFor(s);
  FusionPipeline steps_only{c2};
  int a = 0, b = 0;
  for (const auto& x : samples) {
    auto o = full.process(x);
    if (!o) continue;
    a += static_cast<int>(o->steps.size());
    if (!o->initialised) continue;
    OrientedSample os;
    os.t = x.t;
    os.accel = o->accel;
    os.gyro = o->gyro;
    os.orientation = o->orientation;
    auto o2 = steps_only.processOriented(os);
    if (o2) b += static_cast<int>(o2->steps.size());
  }
  EXPECT_NEAR(a, expected, 1);
  EXPECT_NEAR(b, expected, 1);
}

TEST(FusionPipeline, StepsCarryTheFieldDirectionOfTheHeadingFrame) {
  // A field fixed in the world (yaw 0.6435 rad, dipping), read in the tilted body through a
  // U-turn: every step's field_yaw is the world field's yaw in the pipeline's heading frame,
  // which starts at the true heading (0): equal up to the heading's drift. No magnetometer: NaN.
  WalkSpec s;
  s.turn_start = 8.0;
  const Eigen::Vector3d m_world(0.2, 0.15, -0.4);
  const double field_yaw = std::atan2(m_world.y(), m_world.x());
  std::vector<ImuSample> samples = makeWalk(s);
  std::vector<ImuSample> without = samples;
  for (auto& x : samples) {
    const double psi = test::headingAt(s, x.t - s.stand);
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ())) * s.mount;
    x.mag = q.conjugate() * m_world;
  }
  FusionPipeline p{configFor(s)};
  const WalkRun r = runAll(p, samples);
  std::vector<StepEvent> events = r.events;
  for (const auto& e : p.finish()) events.push_back(e);
  ASSERT_GT(events.size(), 30u);
  for (const auto& e : events) {
    ASSERT_TRUE(std::isfinite(e.field_yaw)) << "step at " << e.t;
    EXPECT_NEAR(wrapAngle(e.field_yaw - field_yaw), 0.0, 3.0 * M_PI / 180) << "step at " << e.t;
  }
  FusionPipeline q{configFor(s)};
  for (const auto& e : runAll(q, without).events) EXPECT_TRUE(std::isnan(e.field_yaw));
}

TEST(FusionPipeline, CalibrationIsApplied) {
  // The sensor reports y = K u + b; the pipeline corrects it back before the attitude.
  WalkSpec s;
  s.walk = 0.0;
  auto samples = makeWalk(s);
  SensorErrorModel acc;
  acc.scale = {1.02, 0.98, 1.01};
  acc.bias = {0.3, -0.2, 0.1};
  for (auto& x : samples) x.accel = acc.distort(x.accel);
  PipelineConfig c = configFor(s);
  c.accel_calibration = acc;
  FusionPipeline p{c};
  WalkRun r = runAll(p, samples);
  EXPECT_NEAR(r.outs.back().accel.norm(), 9.80665, 1e-9);
}

TEST(FusionPipeline, InvalidConfigIsRejected) {
  PipelineConfig c;
  c.max_gap = -1;
  EXPECT_THROW(FusionPipeline{c}, ConfigError);
  c = PipelineConfig{};
  c.accel_calibration.scale.x() = 0.0;
  EXPECT_THROW(FusionPipeline{c}, ConfigError);
  EXPECT_THROW(placementFromString("pocket"), ConfigError);
}

}  // namespace
}  // namespace pdr_fusion
