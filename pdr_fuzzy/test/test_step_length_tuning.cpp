#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "pdr_fuzzy/rule_base_io.h"
#include "pdr_fuzzy/step_length_tuning.h"

using namespace pdr_fuzzy;

namespace {

const std::string kDefaultBase = std::string(PDR_FUZZY_CONFIG_DIR) + "/default_adult.yaml";

// The synthetic walker's true step length: shorter than the default adult and with its own
// dependence on frequency and strength.
double trueLength(double f, double s) { return 0.25 - 0.04 * f + 0.22 * s; }

// A walk of n steps around an operating point (f0 Hz, s0 m/s) with step-to-step scatter.
Walk syntheticWalk(const std::string& name, double f0, double s0, int n, std::mt19937* rng) {
  std::normal_distribution<double> df(0.0, 0.06), ds(0.0, 0.08);
  Walk w;
  w.name = name;
  for (int i = 0; i < n; ++i) {
    StepFeatures s;
    s.frequency = f0 + df(*rng);
    s.strength = std::max(0.05, s0 + ds(*rng));
    s.period = 1.0 / s.frequency;
    w.steps.push_back(s);
    w.distance += trueLength(s.frequency, s.strength);
  }
  return w;
}

double worstRelativeError(const std::vector<WalkResult>& r) {
  double worst = 0.0;
  for (const WalkResult& w : r) worst = std::max(worst, std::abs(w.error()) / w.distance);
  return worst;
}

}  // namespace

TEST(StepLengthTuning, OutputCentresFitAWalkerAndGeneraliseToHeldOutWalks) {
  std::mt19937 rng(7);
  const RuleBase base = loadRuleBase(kDefaultBase);
  std::vector<Walk> train, test;
  const double points[][2] = {{1.3, 0.4}, {1.5, 0.6}, {1.7, 0.8}, {1.9, 1.0},
                              {2.1, 1.2}, {2.3, 1.4}, {1.6, 1.1}, {2.0, 0.7}};
  int i = 0;
  for (const auto& p : points)
    train.push_back(syntheticWalk("train" + std::to_string(i++), p[0], p[1], 40, &rng));
  for (const auto& p : {std::array<double, 2>{1.4, 0.5}, {1.8, 0.9}, {2.2, 1.3}}) {
    test.push_back(syntheticWalk("test", p[0], p[1], 50, &rng));
  }
  TuningReport report;
  const RuleBase tuned = tuneRuleBase(base, train, TuningOptions(), &report);
  const double before = worstRelativeError(evaluateWalks(base, test));
  const double after = worstRelativeError(evaluateWalks(tuned, test));
  std::printf(
      "[ FIGURE ] tuning (output centres, 8 training walks): train RMS %.3f -> %.3f m; "
      "held-out worst distance error %.1f%% -> %.1f%%\n",
      report.rms_before, report.rms_after, 100 * before, 100 * after);
  EXPECT_GT(before, 0.10);  // the default adult is the wrong walker
  EXPECT_LT(report.rms_after, 0.2 * report.rms_before);
  // Cells sharing a term limit what 7 centres can fit: a few percent remain.
  EXPECT_LT(after, 0.05);

  TuningOptions split;
  split.split_cells = true;
  TuningReport split_report;
  const RuleBase per_cell = tuneRuleBase(base, train, split, &split_report);
  const double after_split = worstRelativeError(evaluateWalks(per_cell, test));
  std::printf(
      "[ FIGURE ] tuning (one term per cell, 8 training walks): train RMS %.3f -> %.3f m; "
      "held-out worst distance error %.1f%% -> %.1f%%\n",
      split_report.rms_before, split_report.rms_after, 100 * before, 100 * after_split);
  const size_t cells = base.rules.size() * base.rules[0].size();
  // Common scale and offset, one shift per cell.
  EXPECT_EQ(split_report.parameters, static_cast<int>(2 + cells));
  EXPECT_DOUBLE_EQ(split_report.rms_before, report.rms_before);
  EXPECT_LT(split_report.rms_after, report.rms_after);
  EXPECT_LT(after_split, 0.02);
  EXPECT_EQ(report.parameters, static_cast<int>(2 + base.length.terms.size()));
  // The three longest output terms sit only in cells no walk reaches (strength above 2.3 m/s or
  // 1.8-2.3 m/s at 1.0 Hz): nothing pulls them apart, they only follow the common scale and
  // offset, i.e. one affine map carries all three.
  const size_t last = base.length.terms.size() - 1;
  auto c0 = [&](size_t k) { return base.length.terms[k].mf.centre(); };
  auto c1 = [&](size_t k) { return tuned.length.terms[k].mf.centre(); };
  const double scale = (c1(last) - c1(last - 2)) / (c0(last) - c0(last - 2));
  const double offset = c1(last) - scale * c0(last);
  EXPECT_NEAR(c1(last - 1), scale * c0(last - 1) + offset, 1e-6);
  EXPECT_LT(c1(last), 0.9 * c0(last));  // the synthetic walker's steps are shorter
  EXPECT_GE(tuned.model_std, 0.02);
  // The tuned base survives a file round trip.
  const std::string path = ::testing::TempDir() + "/tuned.yaml";
  saveRuleBase(tuned, path);
  const std::vector<WalkResult> reloaded = evaluateWalks(loadRuleBase(path), test);
  EXPECT_NEAR(worstRelativeError(reloaded), after, 1e-6);
  std::remove(path.c_str());
}

TEST(StepLengthTuning, InputCentresCanBeFittedToo) {
  std::mt19937 rng(11);
  const RuleBase base = loadRuleBase(kDefaultBase);
  std::vector<Walk> train;
  for (double f = 1.3; f < 2.35; f += 0.15) {
    train.push_back(syntheticWalk("w", f, 0.3 + 0.5 * (f - 1.2), 40, &rng));
  }
  TuningOptions outputs_only;
  TuningOptions with_inputs;
  with_inputs.fit_input_centres = true;
  TuningReport a, b;
  tuneRuleBase(base, train, outputs_only, &a);
  const RuleBase tuned = tuneRuleBase(base, train, with_inputs, &b);
  std::printf("[ FIGURE ] tuning train RMS: outputs only %.4f m, outputs + inputs %.4f m\n",
              a.rms_after, b.rms_after);
  EXPECT_EQ(b.parameters,
            static_cast<int>(2 + base.length.terms.size() + base.frequency.terms.size() +
                             base.strength.terms.size()));
  EXPECT_LE(b.rms_after, a.rms_after + 1e-6);
  // Shoulder vertices on the universe bounds did not move.
  EXPECT_DOUBLE_EQ(tuned.frequency.terms[0].mf.parameters()[0], base.frequency.min);
  EXPECT_DOUBLE_EQ(tuned.strength.terms.back().mf.parameters()[3], base.strength.max);
}

TEST(StepLengthTuning, RejectsBadWalks) {
  const RuleBase base = loadRuleBase(kDefaultBase);
  Walk empty;
  empty.name = "empty";
  empty.distance = 10.0;
  EXPECT_THROW(tuneRuleBase(base, {empty}, TuningOptions(), nullptr), std::invalid_argument);
  std::mt19937 rng(1);
  Walk w = syntheticWalk("w", 1.8, 0.9, 10, &rng);
  w.distance = -1.0;
  EXPECT_THROW(tuneRuleBase(base, {w}, TuningOptions(), nullptr), std::invalid_argument);
  EXPECT_THROW(tuneRuleBase(base, {}, TuningOptions(), nullptr), std::invalid_argument);
}

TEST(BaselineFit, WeinbergConstantIsRecovered) {
  // Steps whose true length is exactly 0.40 (p2p)^(1/4): the fit must return K = 0.40 from any
  // start and make the distances exact.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> p2p(2.0, 9.0);
  std::vector<Walk> walks(3);
  for (Walk& w : walks) {
    w.name = "w";
    for (int i = 0; i < 30; ++i) {
      StepFeatures s;
      s.frequency = 1.8;
      s.strength = 0.8;
      s.vertical_p2p = p2p(rng);
      w.steps.push_back(s);
      w.distance += 0.40 * std::pow(s.vertical_p2p, 0.25);
    }
  }
  StepLengthConfig c;
  c.model = "weinberg";
  c.walker_height = 1.87;  // the start scales K by 1.1; the fit absorbs it
  const BaselineFit fit = fitBaseline(c, walks);
  EXPECT_NEAR(fit.value, 0.40, 1e-12);
  EXPECT_NEAR(fit.fitted.weinberg_k, 0.40, 1e-12);
  EXPECT_EQ(fit.fitted.walker_height, 0.0);
  EXPECT_NEAR(fit.rms_after, 0.0, 1e-9);
  EXPECT_GT(fit.rms_before, 1.0);
}

TEST(BaselineFit, HeightModelFitsAnEffectiveHeight) {
  // True steps 0.415 * 1.62 m at 1.85 Hz: from a 1.80 m start the fit finds 1.62 m.
  Walk w;
  w.name = "w";
  for (int i = 0; i < 20; ++i) {
    StepFeatures s;
    s.frequency = 1.85;
    s.strength = 0.9;
    w.steps.push_back(s);
    w.distance += 0.415 * 1.62;
  }
  StepLengthConfig c;
  c.model = "height";
  c.walker_height = 1.80;
  const BaselineFit fit = fitBaseline(c, {w});
  EXPECT_NEAR(fit.fitted.walker_height, 1.62, 1e-12);
  c.model = "fuzzy";
  EXPECT_THROW(fitBaseline(c, {w}), std::invalid_argument);
}
