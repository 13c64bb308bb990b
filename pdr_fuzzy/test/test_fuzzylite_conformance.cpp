// Conformance with Debian's fuzzylite command-line program (a test oracle only; never linked):
// the same FLL base is evaluated by both over a grid of inputs inside the universes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "pdr_fuzzy/mamdani_engine.h"
#include "pdr_fuzzy/rule_base_io.h"

using namespace pdr_fuzzy;

namespace {

const std::string kConfig = PDR_FUZZY_CONFIG_DIR;

std::string fuzzyliteProgram() {
  for (const char* p : {"/usr/bin/fuzzylite", "/usr/local/bin/fuzzylite"}) {
    if (::access(p, X_OK) == 0) return p;
  }
  return "";
}

struct Comparison {
  size_t points = 0;
  double max_diff = 0.0;
};

// Evaluates `fll_path` with fuzzylite and with our engine on an nf x ns grid spanning the
// universes (bounds included) and returns the largest difference.
Comparison compare(const std::string& program, const std::string& fll_path, int nf, int ns) {
  Comparison c;
  MamdaniEngine engine(loadRuleBase(fll_path));
  const RuleBase& b = engine.ruleBase();
  const std::string dir = ::testing::TempDir();
  const std::string in = dir + "/conformance_in.fld", out = dir + "/conformance_out.fld";
  std::vector<std::pair<double, double>> grid;
  {
    std::ofstream o(in);
    o.precision(17);
    for (int i = 0; i < nf; ++i) {
      for (int j = 0; j < ns; ++j) {
        const double f = b.frequency.min + (b.frequency.max - b.frequency.min) * i / (nf - 1);
        const double s = b.strength.min + (b.strength.max - b.strength.min) * j / (ns - 1);
        grid.emplace_back(f, s);
        o << f << ' ' << s << '\n';
      }
    }
  }
  const std::string cmd = program + " -i '" + fll_path + "' -if fll -of fld -d '" + in + "' -o '" +
                          out + "' -decimals 12 -dheader false -dinputs true";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;
  std::ifstream r(out);
  std::string line;
  size_t k = 0;
  while (std::getline(r, line)) {
    std::istringstream ls(line);
    double f, s, y;
    if (!(ls >> f >> s >> y)) continue;
    if (k >= grid.size()) break;
    EXPECT_NEAR(f, grid[k].first, 1e-9);
    EXPECT_NEAR(s, grid[k].second, 1e-9);
    const FuzzyOutput o = engine.evaluate(grid[k].first, grid[k].second);
    EXPECT_TRUE(o.fired);
    EXPECT_FALSE(o.frequency_clamped || o.strength_clamped);
    EXPECT_TRUE(std::isfinite(y)) << "fuzzylite gave " << y << " at " << f << ", " << s;
    const double d = std::abs(o.value - y);
    EXPECT_LT(d, 1e-3) << "at frequency " << f << " strength " << s << ": ours " << o.value
                       << " fuzzylite " << y;
    c.max_diff = std::max(c.max_diff, d);
    ++k;
  }
  EXPECT_EQ(k, grid.size()) << "fuzzylite wrote " << k << " results for " << grid.size()
                            << " inputs";
  c.points = k;
  std::remove(in.c_str());
  std::remove(out.c_str());
  return c;
}

// A base unlike the default: uneven trapezoids, a gaussian input term, an empty cell.
RuleBase unevenBase(bool gaussian_output, int resolution) {
  RuleBase b;
  b.name = gaussian_output ? "uneven_gaussian" : "uneven";
  b.frequency = {"frequency",
                 "Hz",
                 0.5,
                 3.0,
                 {{"SLOW", MembershipFunction::trapezoid(0.5, 0.5, 1.1, 1.9)},
                  {"NORMAL", MembershipFunction::triangle(1.3, 1.7, 2.4)},
                  {"FAST", MembershipFunction::trapezoid(1.8, 2.6, 3.0, 3.0)}}};
  b.strength = {"strength",
                "m/s",
                0.0,
                3.0,
                {{"WEAK", MembershipFunction::trapezoid(0.0, 0.0, 0.4, 1.1)},
                 {"MEDIUM", MembershipFunction::gaussian(1.0, 0.35)},
                 {"STRONG", MembershipFunction::trapezoid(0.9, 1.6, 3.0, 3.0)}}};
  b.length = {"length", "m", 0.2, 1.3, {}};
  if (gaussian_output) {
    b.length.terms = {{"SHORT", MembershipFunction::gaussian(0.45, 0.08)},
                      {"MEDIUM", MembershipFunction::triangle(0.5, 0.68, 0.8)},
                      {"LONG", MembershipFunction::gaussian(0.9, 0.12)}};
  } else {
    b.length.terms = {{"SHORT", MembershipFunction::trapezoid(0.2, 0.3, 0.4, 0.6)},
                      {"MEDIUM", MembershipFunction::triangle(0.5, 0.68, 0.8)},
                      {"LONG", MembershipFunction::trapezoid(0.7, 0.95, 1.1, 1.3)}};
  }
  b.rules = {{0, 0, 1}, {0, 1, 2}, {RuleBase::kNoRule, 2, 2}};
  b.centroid_resolution = resolution;
  return b;
}

}  // namespace

class FuzzyliteConformance : public ::testing::Test {
 protected:
  void SetUp() override {
    program_ = fuzzyliteProgram();
    if (program_.empty()) {
      std::printf(
          "[ SKIP ] fuzzylite conformance: /usr/bin/fuzzylite not installed (Debian "
          "package fuzzylite)\n");
      GTEST_SKIP() << "the fuzzylite program is not installed";
    }
  }
  std::string program_;
};

TEST_F(FuzzyliteConformance, DefaultAdultBase) {
  const Comparison c = compare(program_, kConfig + "/default_adult.fll", 61, 81);
  std::printf(
      "[ FIGURE ] fuzzylite conformance default_adult.fll: %zu points, max |ours - "
      "fuzzylite| = %.3g m\n",
      c.points, c.max_diff);
}

TEST_F(FuzzyliteConformance, UnevenPiecewiseLinearBase) {
  const std::string path = ::testing::TempDir() + "/uneven.fll";
  saveRuleBase(unevenBase(false, 10000), path);
  const Comparison c = compare(program_, path, 51, 61);
  std::printf(
      "[ FIGURE ] fuzzylite conformance uneven piecewise-linear base: %zu points, max "
      "|ours (exact) - fuzzylite (Centroid 10000)| = %.3g m\n",
      c.points, c.max_diff);
  std::remove(path.c_str());
}

TEST_F(FuzzyliteConformance, GaussianOutputBase) {
  const std::string path = ::testing::TempDir() + "/uneven_gaussian.fll";
  saveRuleBase(unevenBase(true, 200), path);
  const Comparison c = compare(program_, path, 51, 61);
  std::printf(
      "[ FIGURE ] fuzzylite conformance gaussian-output base: %zu points, max |ours - "
      "fuzzylite|, both Centroid 200 = %.3g m\n",
      c.points, c.max_diff);
  std::remove(path.c_str());
}
