#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "pdr_fuzzy/mamdani_engine.h"
#include "pdr_fuzzy/rule_base_io.h"

using namespace pdr_fuzzy;

namespace {

const std::string kConfig = PDR_FUZZY_CONFIG_DIR;

std::string errorOf(const std::string& text, bool fll) {
  try {
    if (fll) {
      parseRuleBaseFll(text, "x.fll");
    } else {
      parseRuleBaseYaml(text, "x.yaml");
    }
  } catch (const RuleBaseError& e) {
    return e.what();
  }
  return "no error";
}

const char* kSmallYaml = R"(name: small
inputs:
  frequency:
    unit: Hz
    range: [0, 1]
    terms:
      - {name: LOW, shape: triangle, params: [0, 0, 1]}
      - {name: HIGH, shape: triangle, params: [0, 1, 1]}
  strength:
    unit: m/s
    range: [0, 2]
    terms:
      - {name: ANY, shape: trapezoid, params: [0, 0, 2, 2]}
output:
  length:
    unit: m
    range: [0, 1]
    terms:
      - {name: SHORT, shape: triangle, params: [0, 0.25, 0.5]}
      - {name: LONG, shape: gaussian, params: [0.75, 0.1]}
rules:
  columns: [ANY]
  rows:
    HIGH: [LONG]
    LOW: [SHORT]
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

void expectSameBase(const RuleBase& a, const RuleBase& b) {
  for (auto [va, vb] : {std::pair{&a.frequency, &b.frequency}, std::pair{&a.strength, &b.strength},
                        std::pair{&a.length, &b.length}}) {
    EXPECT_EQ(va->name, vb->name);
    EXPECT_DOUBLE_EQ(va->min, vb->min);
    EXPECT_DOUBLE_EQ(va->max, vb->max);
    ASSERT_EQ(va->terms.size(), vb->terms.size());
    for (size_t i = 0; i < va->terms.size(); ++i) {
      EXPECT_EQ(va->terms[i].name, vb->terms[i].name);
      EXPECT_EQ(va->terms[i].mf.describe(), vb->terms[i].mf.describe());
    }
  }
  EXPECT_EQ(a.rules, b.rules);
  EXPECT_EQ(a.centroid_resolution, b.centroid_resolution);
}

// A full disk shows when the file is flushed, not while the text sits in the stream's buffer.
TEST(RuleBaseYaml, SavingToAFullDiskFailsNamingTheFile) {
  if (!std::ifstream("/dev/full").good()) GTEST_SKIP() << "no /dev/full on this machine";
  const RuleBase b = parseRuleBaseYaml(kSmallYaml, "x");
  std::string e = "(no error)";
  try {
    saveRuleBase(b, "/dev/full");
  } catch (const RuleBaseError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("/dev/full: write failed"), std::string::npos) << e;
}

}  // namespace

TEST(RuleBaseYaml, ParsesTermsAndTheTableByName) {
  const RuleBase b = parseRuleBaseYaml(kSmallYaml, "small.yaml");
  EXPECT_EQ(b.name, "small");
  ASSERT_EQ(b.length.terms.size(), 2u);
  EXPECT_EQ(b.length.terms[1].mf.shape(), Shape::kGaussian);
  // Rows are matched by name, not order: LOW (term 0) -> SHORT (0), HIGH (1) -> LONG (1).
  EXPECT_EQ(b.rules[0][0], 0);
  EXPECT_EQ(b.rules[1][0], 1);
  EXPECT_EQ(b.strength.unit, "m/s");
}

TEST(RuleBaseYaml, RoundTripThroughTheWriters) {
  const RuleBase b = parseRuleBaseYaml(kSmallYaml, "small.yaml");
  expectSameBase(b, parseRuleBaseYaml(toYaml(b), "written.yaml"));
  expectSameBase(b, parseRuleBaseFll(toFll(b), "written.fll"));
}

TEST(RuleBaseYaml, ErrorsNameFileLineAndField) {
  std::string e = errorOf(replaced(kSmallYaml, "shape: gaussian", "shape: bell"), false);
  EXPECT_NE(e.find("x.yaml:20: output.length.terms[1].shape: unknown shape 'bell'"),
            std::string::npos)
      << e;
  e = errorOf(replaced(kSmallYaml, "params: [0, 0, 1]}", "params: [0, 1]}"), false);
  EXPECT_NE(e.find("x.yaml:7: inputs.frequency.terms[0].params: triangle takes 3 numbers"),
            std::string::npos)
      << e;
  e = errorOf(replaced(kSmallYaml, "HIGH: [LONG]", "HIGH: [MEDIUM]"), false);
  EXPECT_NE(e.find("x.yaml:24: rules.rows.HIGH[0]: 'MEDIUM' is not a length term"),
            std::string::npos)
      << e;
  e = errorOf(replaced(kSmallYaml, "    LOW: [SHORT]\n", ""), false);
  EXPECT_NE(e.find("rules.rows: must have one row for each of the 2 frequency terms"),
            std::string::npos)
      << e;
  e = errorOf(replaced(kSmallYaml, "range: [0, 2]", "range: [2, 0]"), false);
  EXPECT_NE(e.find("x.yaml:11: inputs.strength.range: needs min < max"), std::string::npos) << e;
  e = errorOf(replaced(kSmallYaml, "name: small", "name: small\nmodel_sd: 1"), false);
  EXPECT_NE(e.find("x.yaml:2: root.model_sd: unknown key"), std::string::npos) << e;
  e = errorOf(replaced(kSmallYaml, "name: small", "name: small\nname: other"), false);
  EXPECT_NE(e.find("x.yaml:2: root.name: given twice"), std::string::npos) << e;
  e = errorOf(replaced(kSmallYaml, "[0, 0.25, 0.5]", "[0, 0.25, x]"), false);
  EXPECT_NE(e.find("output.length.terms[0].params[2]: expected a number, got 'x'"),
            std::string::npos)
      << e;
  e = errorOf("name: [unclosed", false);
  EXPECT_NE(e.find("x.yaml:"), std::string::npos) << e;
}

TEST(RuleBaseFll, ParsesRulesInEitherOrderAndChecksThem) {
  const RuleBase b = parseRuleBaseYaml(kSmallYaml, "small.yaml");
  std::string fll = toFll(b);
  // Swap the antecedents of one rule: same meaning.
  fll = replaced(fll, "if frequency is HIGH and strength is ANY",
                 "if strength is ANY and frequency is HIGH");
  expectSameBase(b, parseRuleBaseFll(fll, "swapped.fll"));

  std::string e = errorOf(replaced(fll, "defuzzifier: Centroid", "defuzzifier: Bisector"), true);
  EXPECT_NE(e.find("x.fll:"), std::string::npos);
  EXPECT_NE(e.find("length.defuzzifier: only 'Centroid [resolution]'"), std::string::npos) << e;
  e = errorOf(replaced(fll, "then length is LONG", "then length is very LONG"), true);
  EXPECT_NE(e.find("RuleBlock.rule: expected 'if <input> is <term>"), std::string::npos) << e;
  e = errorOf(replaced(fll, "Triangle 0 0 1", "Bell 0 0 1"), true);
  EXPECT_NE(e.find("x.fll:6: frequency.term LOW: unsupported term shape 'Bell'"), std::string::npos)
      << e;
  e = errorOf(replaced(fll, "implication: Minimum", "implication: AlgebraicProduct"), true);
  EXPECT_NE(e.find("RuleBlock.implication: only Minimum"), std::string::npos) << e;
  e = errorOf(replaced(fll, "strength is ANY then", "strength is SOME then"), true);
  EXPECT_NE(e.find("'SOME' is not a term of 'strength'"), std::string::npos) << e;
  // A conflicting second rule for the same cell.
  e = errorOf(fll + "  rule: if frequency is LOW and strength is ANY then length is LONG\n", true);
  EXPECT_NE(e.find("a second rule for LOW and ANY"), std::string::npos) << e;
}

TEST(RuleBaseFll, ReadsAFuzzyliteStyleFileWithHeights) {
  const char* text = R"(Engine: styled
description: written by hand
InputVariable: f
  enabled: true
  range: 0.000 2.000
  lock-range: false
  term: A Triangle 0.000 0.000 2.000 1.000
  term: B Triangle 0.000 2.000 2.000
InputVariable: s
  enabled: true
  range: 0.000 1.000
  lock-range: true
  term: C Trapezoid 0.000 0.000 1.000 1.000
OutputVariable: y
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: nan
  lock-previous: false
  term: P Triangle 0.000 0.250 0.500
  term: Q Triangle 0.500 0.750 1.000
RuleBlock: mamdani
  enabled: true
  conjunction: Minimum
  disjunction: none
  implication: Minimum
  activation: General
  rule: if f is A and s is C then y is P
  rule: if f is B and s is C then y is Q
)";
  const RuleBase b = parseRuleBaseFll(text, "styled.fll");
  EXPECT_EQ(b.frequency.name, "f");
  EXPECT_EQ(b.length.name, "y");
  EXPECT_EQ(b.centroid_resolution, 200);
  MamdaniEngine e(b);
  EXPECT_NEAR(e.evaluate(0.0, 0.5).value, 0.25, 1e-12);
  EXPECT_NEAR(e.evaluate(2.0, 0.5).value, 0.75, 1e-12);
}

TEST(RuleBaseFiles, LoadReportsCoverageHolesWithTheFileName) {
  const std::string path = ::testing::TempDir() + "/holes.yaml";
  {
    std::ofstream o(path);
    o << replaced(kSmallYaml, "params: [0, 1, 1]", "params: [0.6, 1, 1]").replace(0, 0, "");
  }
  std::string e;
  try {
    RuleBase b = parseRuleBaseYaml(kSmallYaml, "x");
    // LOW 0 0 0.4 and HIGH 0.6 1 1 leave a gap.
    b.frequency.terms[0].mf = MembershipFunction::triangle(0.0, 0.0, 0.4);
    b.frequency.terms[1].mf = MembershipFunction::triangle(0.6, 1.0, 1.0);
    saveRuleBase(b, path);
    loadRuleBase(path);
  } catch (const RuleBaseError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find(path + ": rule base 'small' does not cover its inputs: no rule fires for "
                          "frequency = 0.4 Hz"),
            std::string::npos)
      << e;
  std::remove(path.c_str());
  EXPECT_THROW(loadRuleBase("/nonexistent/base.yaml"), RuleBaseError);
  EXPECT_THROW(loadRuleBase(kConfig + "/default_adult.txt"), RuleBaseError);
  // A folder named like a base (it opened as an empty stream: "the file is not a YAML mapping",
  // or for .fll "found 0 input variables").
  for (const char* name : {"/folder_base.yaml", "/folder_base.fll"}) {
    const std::string folder = ::testing::TempDir() + name;
    std::filesystem::create_directories(folder);
    try {
      loadRuleBase(folder);
      ADD_FAILURE() << "no error for " << folder;
    } catch (const RuleBaseError& err) {
      EXPECT_EQ(std::string(err.what()), folder + ": is a folder, not a rule-base file");
    }
    std::filesystem::remove_all(folder);
  }
}

TEST(DefaultAdultBase, YamlAndFllAreTheSameBase) {
  const RuleBase y = loadRuleBase(kConfig + "/default_adult.yaml");
  const RuleBase f = loadRuleBase(kConfig + "/default_adult.fll");
  expectSameBase(y, f);
  EXPECT_DOUBLE_EQ(y.reference_height, 1.70);
  EXPECT_EQ(y.rules.size(), 6u);
  EXPECT_EQ(y.rules[0].size(), 9u);
}

// The design relation (README, "The default base"): the inverted pendulum of leg length
// l = 0.53 h whose arc spans L / K of the step (K = 1.25), with its step-to-step transition: the
// strength is twice the vertical velocity change v L / (K l) at v = L f, S = 2 f L^2 / (K l), so
// L = sqrt(K l S / (2 f)).
static double pendulumLength(double height, double f, double s) {
  const double leg = 0.53 * height;
  return std::sqrt(1.25 * leg * s / (2.0 * f));
}

// The vertex where a Ruspini term of the design peaks alone: a triangle's apex, a shoulder's inner
// vertex.
static double peak(const Variable& v, size_t i) {
  const auto& p = v.terms[i].mf.parameters();
  return i == 0 && v.terms[i].mf.shape() == Shape::kTrapezoid ? p[2] : p[1];
}

TEST(DefaultAdultBase, TracksItsDesignRelationOverTypicalWalking) {
  MamdaniEngine e(loadRuleBase(kConfig + "/default_adult.yaml"));
  double worst = 0.0, worst_dip = 0.0;
  for (double f = 1.3; f <= 2.4001; f += 0.05) {
    double previous = 0.0;
    for (double s = 0.3; s <= 2.0001; s += 0.05) {
      const FuzzyOutput o = e.evaluate(f, s);
      ASSERT_TRUE(o.fired);
      worst = std::max(worst, std::abs(o.value - pendulumLength(1.70, f, s)));
      worst_dip = std::max(worst_dip, previous - o.value);
      previous = o.value;
    }
  }
  std::printf(
      "[ FIGURE ] default_adult: worst |fuzzy - design relation| = %.4f m, worst dip with "
      "growing strength = %.4f m over f 1.3-2.4 Hz, S 0.3-2.0 m/s\n",
      worst, worst_dip);
  EXPECT_LT(worst, 0.035);
  // Max-min centroids ripple between term centres; the ripple stays small.
  EXPECT_LT(worst_dip, 0.01);
  // At the term centres a single rule fires fully: the output is that cell's term centre, within
  // half the 2.5 cm output grid of the relation; it grows with strength and, at a given strength,
  // shrinks with frequency (a faster step of the same strength moves the waist less).
  const RuleBase& b = e.ruleBase();
  for (size_t i = 0; i < b.frequency.terms.size(); ++i) {
    for (size_t j = 0; j < b.strength.terms.size(); ++j) {
      const double fc = peak(b.frequency, i), sc = peak(b.strength, j);
      const double v = e.evaluate(fc, sc).value;
      const double centre = b.length.terms[b.rules[i][j]].mf.centre();
      EXPECT_NEAR(v, centre, 1e-12);
      EXPECT_NEAR(v, pendulumLength(1.70, fc, sc), 0.0125 + 1e-9) << fc << " Hz " << sc << " m/s";
      if (j > 0) {
        EXPECT_GT(centre, b.length.terms[b.rules[i][j - 1]].mf.centre());
      }
      if (i > 0) {
        EXPECT_LE(centre, b.length.terms[b.rules[i - 1][j]].mf.centre());
      }
    }
  }
  EXPECT_EQ(e.counters().frequency_clamped + e.counters().strength_clamped, 0u);
}

TEST(DefaultAdultBase, DynamicSimilarityCarriesTheRelationToOtherHeights) {
  // Scaled to 1.50 m and 1.95 m walkers, the base tracks the pendulum of their own leg length as
  // closely as the 1.70 m base tracks its own (inputs mapped by the same similarity).
  for (double height : {1.50, 1.95}) {
    RuleBase scaled = loadRuleBase(kConfig + "/default_adult.yaml");
    scaleForHeight(&scaled, height);
    EXPECT_DOUBLE_EQ(scaled.reference_height, height);
    MamdaniEngine e(scaled);
    const double r = height / 1.70;
    double worst = 0.0;
    for (double f = 1.3; f <= 2.4001; f += 0.05) {
      for (double s = 0.3; s <= 2.0001; s += 0.05) {
        const double fh = f / std::sqrt(r), sh = s * std::sqrt(r);
        worst =
            std::max(worst, std::abs(e.evaluate(fh, sh).value - pendulumLength(height, fh, sh)));
      }
    }
    EXPECT_LT(worst, 0.035 * r) << height;
  }
  RuleBase no_height = loadRuleBase(kConfig + "/default_adult.yaml");
  no_height.reference_height = 0.0;
  EXPECT_THROW(scaleForHeight(&no_height, 1.8), std::invalid_argument);
}
