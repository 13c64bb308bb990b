#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <stdexcept>

#include "pdr_fuzzy/mamdani_engine.h"

using pdr_fuzzy::FuzzyOutput;
using pdr_fuzzy::MamdaniEngine;
using pdr_fuzzy::MembershipFunction;
using pdr_fuzzy::RuleBase;
using pdr_fuzzy::Term;
using pdr_fuzzy::Variable;

// Counts heap allocations so a test can show evaluate() allocates nothing. (GCC's
// -Wmismatched-new-delete cannot see that the replaced new and delete pair malloc with free.)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

// Inputs: frequency LOW = shoulder triangle 0 0 1, HIGH = 0 1 1 on [0, 1]; strength ANY =
// trapezoid over the whole universe [0, 1]. Each frequency row concludes one output term.
RuleBase twoRowBase(Variable length, int low_term, int high_term) {
  RuleBase b;
  b.name = "test";
  b.frequency = {"frequency",
                 "Hz",
                 0.0,
                 1.0,
                 {{"LOW", MembershipFunction::triangle(0.0, 0.0, 1.0)},
                  {"HIGH", MembershipFunction::triangle(0.0, 1.0, 1.0)}}};
  b.strength = {
      "strength", "m/s", 0.0, 1.0, {{"ANY", MembershipFunction::trapezoid(0.0, 0.0, 1.0, 1.0)}}};
  b.length = std::move(length);
  b.rules = {{low_term}, {high_term}};
  return b;
}

// Brute-force centroid of max_k min(alpha_k, mu_k) by the midpoint rule (independent check).
double bruteCentroid(const Variable& out, const std::vector<double>& alpha, int n) {
  double a = 0.0, m = 0.0;
  const double dx = (out.max - out.min) / n;
  for (int i = 0; i < n; ++i) {
    const double x = out.min + (i + 0.5) * dx;
    double mu = 0.0;
    for (size_t k = 0; k < out.terms.size(); ++k) {
      mu = std::max(mu, std::min(alpha[k], out.terms[k].mf(x)));
    }
    a += mu;
    m += mu * x;
  }
  return m / a;
}

}  // namespace

TEST(MamdaniEngine, RightTriangleCentroidIsOneThird) {
  // Output: right triangle 0 0 3 on [0, 3]; frequency 0 fires LOW fully -> centroid 3/3 = 1.
  Variable len{"length",
               "m",
               0.0,
               3.0,
               {{"A", MembershipFunction::triangle(0.0, 0.0, 3.0)},
                {"B", MembershipFunction::triangle(2.0, 3.0, 3.0)}}};
  MamdaniEngine e(twoRowBase(len, 0, 1));
  const FuzzyOutput o = e.evaluate(0.0, 0.5);
  ASSERT_TRUE(o.fired);
  EXPECT_DOUBLE_EQ(e.activation(0), 1.0);
  EXPECT_DOUBLE_EQ(e.activation(1), 0.0);
  EXPECT_NEAR(o.value, 1.0, 1e-12);
}

TEST(MamdaniEngine, ClippedRightTriangle) {
  // Frequency 0.5: LOW = HIGH = 0.5. Both rows conclude A (0 0 3): min(0.5, 1 - y/3) has
  // area 0.75 + 0.375 = 1.125 and moment 0.5625 + 0.75 = 1.3125 -> centroid 7/6.
  Variable len{"length", "m", 0.0, 3.0, {{"A", MembershipFunction::triangle(0.0, 0.0, 3.0)}}};
  MamdaniEngine e(twoRowBase(len, 0, 0));
  const FuzzyOutput o = e.evaluate(0.5, 0.2);
  EXPECT_DOUBLE_EQ(e.activation(0), 0.5);
  EXPECT_NEAR(o.value, 7.0 / 6.0, 1e-12);
}

TEST(MamdaniEngine, TwoOverlappingTermsHandComputed) {
  // Activations 1 (A = 0 1 2) and 0.5 (B = 1 2 3): LOW = trapezoid 0 0 0.5 1 and HIGH =
  // triangle 0 1 1 give LOW = 1 and HIGH = 0.5 at frequency 0.5.
  Variable len{"length",
               "m",
               0.0,
               3.0,
               {{"A", MembershipFunction::triangle(0.0, 1.0, 2.0)},
                {"B", MembershipFunction::triangle(1.0, 2.0, 3.0)}}};
  RuleBase b = twoRowBase(len, 0, 1);
  b.frequency.terms[0].mf = MembershipFunction::trapezoid(0.0, 0.0, 0.5, 1.0);
  MamdaniEngine e(b);
  const FuzzyOutput o = e.evaluate(0.5, 0.0);
  EXPECT_DOUBLE_EQ(e.activation(0), 1.0);
  EXPECT_DOUBLE_EQ(e.activation(1), 0.5);
  // Pieces: y on [0,1]; 2-y on [1,1.5]; 0.5 on [1.5,2.5]; 3-y on [2.5,3]:
  // area 0.5 + 0.375 + 0.5 + 0.125 = 1.5, moment 1/3 + 11/24 + 1 + 1/3 = 2.125 -> 17/12.
  EXPECT_NEAR(o.value, 17.0 / 12.0, 1e-12);
}

TEST(MamdaniEngine, CrossingBetweenVerticesIsTraced) {
  // A = 0 1 2 and B = 0.5 1.5 2.5 both fully active on [0, 2.5] cross at 1.25, between
  // vertices; the union is symmetric about 1.25.
  Variable len{"length",
               "m",
               0.0,
               2.5,
               {{"A", MembershipFunction::triangle(0.0, 1.0, 2.0)},
                {"B", MembershipFunction::triangle(0.5, 1.5, 2.5)}}};
  RuleBase b = twoRowBase(len, 0, 1);
  b.frequency.terms[0].mf = MembershipFunction::trapezoid(0.0, 0.0, 1.0, 1.0);
  MamdaniEngine e(b);
  EXPECT_NEAR(e.evaluate(1.0, 0.0).value, 1.25, 1e-12);
}

TEST(MamdaniEngine, OutputClippedToTheUniverse) {
  // A trapezoid 0 1 2 5 on a universe [0, 2]: the set integrated is the part in [0, 2]:
  // y on [0,1], 1 on [1,2]: area 1.5, moment 1/3 + 1.5 -> 11/9.
  Variable len{"length", "m", 0.0, 2.0, {{"A", MembershipFunction::trapezoid(0.0, 1.0, 2.0, 5.0)}}};
  MamdaniEngine e(twoRowBase(len, 0, 0));
  EXPECT_NEAR(e.evaluate(0.0, 0.0).value, 11.0 / 9.0, 1e-12);
}

TEST(MamdaniEngine, MinConjunctionOfTheInputs) {
  // Strength terms WEAK 0 0 1 and STRONG 0 1 1; rule table: LOW/WEAK -> A, others -> none except
  // HIGH/STRONG -> B. At f = 0.25 (LOW .75, HIGH .25) and s = 0.4 (WEAK .6, STRONG .4):
  // A = min(.75, .6) = .6, B = min(.25, .4) = .25.
  Variable len{"length",
               "m",
               0.0,
               3.0,
               {{"A", MembershipFunction::triangle(0.0, 1.0, 2.0)},
                {"B", MembershipFunction::triangle(1.0, 2.0, 3.0)}}};
  RuleBase b = twoRowBase(len, 0, 1);
  b.strength.terms = {{"WEAK", MembershipFunction::triangle(0.0, 0.0, 1.0)},
                      {"STRONG", MembershipFunction::triangle(0.0, 1.0, 1.0)}};
  b.rules = {{0, 1}, {0, 1}};
  MamdaniEngine e(b);
  e.evaluate(0.25, 0.4);
  // A: max(min(.75,.6), min(.25,.6)) = .6; B: max(min(.75,.4), min(.25,.4)) = .4.
  EXPECT_DOUBLE_EQ(e.activation(0), 0.6);
  EXPECT_DOUBLE_EQ(e.activation(1), 0.4);
}

TEST(MamdaniEngine, ExactCentroidMatchesBruteForceOnRandomBases) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Variable len{"length", "m", 0.0, 2.0, {}};
    const int n = 1 + trial % 5;
    for (int k = 0; k < n; ++k) {
      double p[4] = {u(rng) * 2.0, u(rng) * 2.0, u(rng) * 2.0, u(rng) * 2.0};
      std::sort(p, p + 4);
      if (p[3] - p[0] < 0.05) p[3] = p[0] + 0.05;
      len.terms.push_back(
          {"T" + std::to_string(k), k % 2 ? MembershipFunction::trapezoid(p[0], p[1], p[2], p[3])
                                          : MembershipFunction::triangle(p[0], p[1], p[3])});
    }
    // One frequency term per output term, all overlapping: evaluating at f gives random-ish
    // activations.
    RuleBase b;
    b.name = "random";
    b.frequency = {"frequency", "Hz", 0.0, 1.0, {}};
    b.strength = {
        "strength", "m/s", 0.0, 1.0, {{"ANY", MembershipFunction::trapezoid(0.0, 0.0, 1.0, 1.0)}}};
    for (int k = 0; k < n; ++k) {
      const double c = u(rng);
      b.frequency.terms.push_back(
          {"F" + std::to_string(k), MembershipFunction::triangle(c - 1.5, c, c + 1.5)});
      b.rules.push_back({k});
    }
    b.length = len;
    MamdaniEngine e(b);
    const double f = u(rng);
    const FuzzyOutput o = e.evaluate(f, 0.5);
    std::vector<double> alpha(n);
    for (int k = 0; k < n; ++k) alpha[k] = e.activation(k);
    ASSERT_TRUE(o.fired);
    EXPECT_NEAR(o.value, bruteCentroid(len, alpha, 200000), 1e-7) << "trial " << trial;
  }
}

TEST(MamdaniEngine, GaussianOutputUsesTheMidpointRule) {
  // A symmetric gaussian inside its universe has its centroid at the mean (sampled).
  Variable len{"length", "m", 0.0, 2.0, {{"G", MembershipFunction::gaussian(0.8, 0.1)}}};
  RuleBase b = twoRowBase(len, 0, 0);
  b.centroid_resolution = 2000;
  MamdaniEngine e(b);
  EXPECT_FALSE(e.exactCentroid());
  EXPECT_NEAR(e.evaluate(0.3, 0.5).value, 0.8, 1e-9);
}

TEST(MamdaniEngine, UncoveredRegionIsNamedAtLoad) {
  Variable len{"length", "m", 0.0, 1.0, {{"A", MembershipFunction::triangle(0.0, 0.5, 1.0)}}};
  RuleBase b = twoRowBase(len, 0, 0);
  // LOW 0 0 0.4 and HIGH 0.6 1 1 leave frequency in (0.4, 0.6) without a term.
  b.frequency.terms[0].mf = MembershipFunction::triangle(0.0, 0.0, 0.4);
  b.frequency.terms[1].mf = MembershipFunction::triangle(0.6, 1.0, 1.0);
  try {
    MamdaniEngine e(b);
    FAIL() << "no error for an uncovered region";
  } catch (const std::invalid_argument& err) {
    const std::string m = err.what();
    EXPECT_NE(m.find("frequency = 0.4 Hz"), std::string::npos) << m;
    EXPECT_NE(m.find("more uncovered"), std::string::npos) << m;
  }
}

TEST(MamdaniEngine, UncoveredPointBetweenAdjacentTriangles) {
  // LOW 0 0 0.5, HIGH 0.5 1 1: both are 0 at exactly 0.5 -> a NaN hole at one point.
  Variable len{"length", "m", 0.0, 1.0, {{"A", MembershipFunction::triangle(0.0, 0.5, 1.0)}}};
  RuleBase b = twoRowBase(len, 0, 0);
  b.frequency.terms[0].mf = MembershipFunction::triangle(0.0, 0.0, 0.5);
  b.frequency.terms[1].mf = MembershipFunction::triangle(0.5, 1.0, 1.0);
  EXPECT_THROW(MamdaniEngine e(b), std::invalid_argument);
}

TEST(MamdaniEngine, EmptyCellLeavesAHole) {
  Variable len{"length", "m", 0.0, 1.0, {{"A", MembershipFunction::triangle(0.0, 0.5, 1.0)}}};
  RuleBase b = twoRowBase(len, 0, RuleBase::kNoRule);
  try {
    MamdaniEngine e(b);
    FAIL();
  } catch (const std::invalid_argument& err) {
    // Only HIGH covers frequency = 1 and its cell is empty.
    EXPECT_NE(std::string(err.what()).find("frequency = 1 Hz and strength"), std::string::npos)
        << err.what();
  }
}

TEST(MamdaniEngine, OutOfUniverseInputsClampAndAreCounted) {
  Variable len{"length",
               "m",
               0.0,
               3.0,
               {{"A", MembershipFunction::triangle(0.0, 1.0, 2.0)},
                {"B", MembershipFunction::triangle(1.0, 2.0, 3.0)}}};
  MamdaniEngine e(twoRowBase(len, 0, 1));
  const double at_max = e.evaluate(1.0, 0.5).value;
  const FuzzyOutput o = e.evaluate(7.0, -2.0);
  EXPECT_TRUE(o.frequency_clamped);
  EXPECT_TRUE(o.strength_clamped);
  EXPECT_DOUBLE_EQ(o.value, at_max);
  EXPECT_EQ(e.counters().frequency_clamped, 1u);
  EXPECT_EQ(e.counters().strength_clamped, 1u);
  EXPECT_EQ(e.counters().evaluations, 2u);
}

TEST(MamdaniEngine, NanInputFiresNoRuleAndIsCounted) {
  Variable len{"length", "m", 0.0, 3.0, {{"A", MembershipFunction::triangle(0.0, 1.0, 2.0)}}};
  MamdaniEngine e(twoRowBase(len, 0, 0));
  const FuzzyOutput o = e.evaluate(std::nan(""), 0.5);
  EXPECT_FALSE(o.fired);
  EXPECT_TRUE(std::isnan(o.value));
  EXPECT_EQ(e.counters().no_rule_fired, 1u);
}

TEST(MamdaniEngine, OutputTermOutsideTheUniverseIsRejected) {
  Variable len{"length", "m", 0.0, 1.0, {{"A", MembershipFunction::triangle(1.0, 1.5, 2.0)}}};
  EXPECT_THROW(MamdaniEngine e(twoRowBase(len, 0, 0)), std::invalid_argument);
}

TEST(MamdaniEngine, EvaluateAllocatesNothing) {
  Variable len{"length",
               "m",
               0.0,
               3.0,
               {{"A", MembershipFunction::triangle(0.0, 1.0, 2.0)},
                {"B", MembershipFunction::trapezoid(1.0, 2.0, 2.5, 3.0)}}};
  MamdaniEngine e(twoRowBase(len, 0, 1));
  const long before = g_allocations.load();
  double sum = 0.0;
  for (int i = 0; i <= 100; ++i) sum += e.evaluate(i / 100.0, 0.5).value;
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_TRUE(std::isfinite(sum));
}
