#include <gtest/gtest.h>

#include <cmath>

#include "pdr_fuzzy/step_length_estimator.h"

using namespace pdr_fuzzy;

namespace {

const std::string kDefaultBase = std::string(PDR_FUZZY_CONFIG_DIR) + "/default_adult.yaml";

StepFeatures step(double f, double s, double p2p = 0.0) {
  StepFeatures x;
  x.frequency = f;
  x.strength = s;
  x.vertical_p2p = p2p;
  x.period = 1.0 / f;
  return x;
}

std::string errorOf(const StepLengthConfig& c) {
  try {
    makeStepLengthEstimator(c);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(StepLengthEstimator, EveryModelIsSelectableByName) {
  for (const std::string& name : stepLengthModelNames()) {
    StepLengthConfig c;
    c.model = name;
    c.rule_base = kDefaultBase;
    c.walker_height = 1.75;
    auto e = makeStepLengthEstimator(c);
    EXPECT_EQ(e->name(), name);
    const StepLengthEstimate est = e->estimate(step(1.85, 0.86, 5.0));
    EXPECT_TRUE(est.valid) << name;
    if (name == "fuzzy") {
      // The default base is the inverted pendulum with its step-to-step transition (leg
      // l = 0.53 h = 0.9275 m, K = 1.25): sqrt(1.25 * 0.9275 * 0.86 / (2 * 1.85)) = 0.5191 m,
      // within the base's output grain.
      EXPECT_NEAR(est.length, 0.5191, 0.03) << name;
    } else {
      // The baselines are calibrated to 0.415 h at a normal step.
      EXPECT_NEAR(est.length, 0.415 * 1.75, 1e-3) << name;
    }
  }
}

TEST(StepLengthEstimator, WeinbergFourthRoot) {
  WeinbergStepLength w(0.5, 0.02);
  EXPECT_NEAR(w.estimate(step(2.0, 1.0, 16.0)).length, 1.0, 1e-12);
  EXPECT_NEAR(w.estimate(step(2.0, 1.0, 81.0)).length, 1.5, 1e-12);
  EXPECT_NEAR(w.estimate(step(2.0, 1.0, 81.0)).variance, 0.0004, 1e-15);
}

TEST(StepLengthEstimator, KimCubeRootOfMeanAcceleration) {
  KimStepLength k(0.6, 0.0);
  // strength 4 m/s over 0.5 s: mean |a| = 8 m/s^2, cbrt = 2.
  StepFeatures s = step(2.0, 4.0);
  EXPECT_NEAR(k.estimate(s).length, 1.2, 1e-12);
  // Without a period, 1 / frequency is used.
  s.period = 0.0;
  EXPECT_NEAR(k.estimate(s).length, 1.2, 1e-12);
  // dL/dS = L / (3 S) = 0.1 m per m/s; variance 0.04 -> 0.0004 m^2.
  s.strength_variance = 0.04;
  EXPECT_NEAR(k.estimate(s).variance, 0.0004, 1e-12);
}

TEST(StepLengthEstimator, ConstantAndHeight) {
  ConstantStepLength c(0.65, 0.1);
  EXPECT_DOUBLE_EQ(c.estimate(step(1.0, 0.1)).length, 0.65);
  EXPECT_DOUBLE_EQ(c.estimate(step(1.0, 0.1)).variance, 0.01);
  HeightStepLength h(1.80, 0.05);
  EXPECT_NEAR(h.estimate(step(1.85, 0.8)).length, 0.415 * 1.80, 1e-12);
  // 0.7 Hz is below the model's 1-3 Hz: clamped to 1 Hz and counted.
  const StepLengthEstimate slow = h.estimate(step(0.7, 0.3));
  EXPECT_TRUE(slow.out_of_range);
  EXPECT_NEAR(slow.length, 0.415 * 1.80 * std::pow(1.0 / 1.85, 0.72), 1e-12);
  EXPECT_EQ(h.counters().out_of_range, 1u);
  // 2.2 Hz: (2.2 / 1.85)^0.72 = 1.1328.
  EXPECT_NEAR(h.estimate(step(2.2, 1.0)).length, 0.747 * 1.13283, 1e-4);
}

TEST(StepLengthEstimator, FuzzyDefaultBaseAndHeightScaling) {
  StepLengthConfig c;
  c.model = "fuzzy";
  c.rule_base = kDefaultBase;
  auto plain = makeStepLengthEstimator(c);
  // At the centres of NORMAL (1.9 Hz) and MEDIUM (1.05 m/s) only that cell fires: L0550,
  // 0.55 m (the design relation's sqrt(1.25 * 0.901 * 1.05 / 3.8) = 0.558 m on the 2.5 cm grid).
  EXPECT_NEAR(plain->estimate(step(1.9, 1.05)).length, 0.55, 1e-12);
  EXPECT_NEAR(plain->estimate(step(1.9, 1.05)).variance, 0.05 * 0.05, 1e-15);
  c.walker_height = 1.87;  // r = 1.1 x the base's 1.70 m
  auto tall = makeStepLengthEstimator(c);
  // Dynamic similarity: the same cell sits at 1.9 / sqrt(1.1) Hz and 1.05 sqrt(1.1) m/s and
  // concludes 1.1 x 0.55 m, with 1.1 x the model sd.
  const StepFeatures similar = step(1.9 / std::sqrt(1.1), 1.05 * std::sqrt(1.1));
  EXPECT_NEAR(tall->estimate(similar).length, 0.605, 1e-9);
  EXPECT_NEAR(tall->estimate(similar).variance, 0.055 * 0.055, 1e-12);
  // Output-only scaling would have read the unscaled cell at the unscaled point.
  EXPECT_GT(std::abs(tall->estimate(step(1.9, 1.05)).length - 0.605), 0.005);
}

TEST(StepLengthEstimator, FuzzyPropagatesInputVariance) {
  StepLengthConfig c;
  c.rule_base = kDefaultBase;
  auto e = makeStepLengthEstimator(c);
  // At f = 1.75 Hz, s = 0.62 m/s (between the centres of WEAK and RATHER_WEAK, away from any
  // vertex) the output grows with strength: var = model var + slope^2 var_s, slope from a wider
  // difference.
  StepFeatures s = step(1.75, 0.62);
  const double base_var = e->estimate(s).variance;
  const double l0 = e->estimate(step(1.75, 0.61)).length, l1 = e->estimate(step(1.75, 0.63)).length;
  const double slope = (l1 - l0) / 0.02;
  ASSERT_GT(std::abs(slope), 0.01);
  s.strength_variance = 0.01;
  EXPECT_NEAR(e->estimate(s).variance, base_var + slope * slope * 0.01, 2e-5);
}

TEST(StepLengthEstimator, InvalidAndOutOfRangeInputsAreCounted) {
  StepLengthConfig c;
  c.rule_base = kDefaultBase;
  auto e = makeStepLengthEstimator(c);
  EXPECT_FALSE(e->estimate(step(NAN, 0.5)).valid);
  EXPECT_FALSE(e->estimate(step(0.0, 0.5)).valid);
  EXPECT_FALSE(e->estimate(step(1.8, -0.1)).valid);
  EXPECT_TRUE(std::isnan(e->estimate(step(1.8, INFINITY)).length));
  const StepLengthEstimate far = e->estimate(step(5.0, 9.0));
  EXPECT_TRUE(far.valid);
  EXPECT_TRUE(far.out_of_range);
  EXPECT_EQ(e->counters().steps, 5u);
  EXPECT_EQ(e->counters().invalid_inputs, 4u);
  EXPECT_EQ(e->counters().out_of_range, 1u);
  EXPECT_EQ(e->counters().no_rule_fired, 0u);
}

TEST(StepLengthEstimator, ConfigErrorsNameTheField) {
  StepLengthConfig c;
  c.model = "linear";
  EXPECT_NE(errorOf(c).find("model = 'linear' is not one of fuzzy, weinberg"), std::string::npos);
  c.model = "fuzzy";
  EXPECT_NE(errorOf(c).find("rule_base is empty"), std::string::npos);
  c.rule_base = "/nonexistent.yaml";
  EXPECT_NE(errorOf(c).find("/nonexistent.yaml: cannot open"), std::string::npos);
  c.model = "height";
  EXPECT_NE(errorOf(c).find("needs walker_height"), std::string::npos);
  c.walker_height = 4.0;
  EXPECT_NE(errorOf(c).find("walker_height [m] = 4 is outside [0.5, 2.5]"), std::string::npos)
      << errorOf(c);
  c.walker_height = 0.0;
  c.model = "weinberg";
  c.weinberg_k = -1.0;
  EXPECT_NE(errorOf(c).find("weinberg_k = -1 is outside"), std::string::npos) << errorOf(c);
}
