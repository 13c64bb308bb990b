// Runs the pdr_tune_step_length executable on synthetic steps.csv walks.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>

#include "pdr_fuzzy/rule_base_io.h"
#include "pdr_fuzzy/step_length_tuning.h"

using namespace pdr_fuzzy;

namespace {

int run(const std::string& args, std::string* output) {
  const std::string cmd = std::string(PDR_TUNE_TOOL) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[512];
  output->clear();
  while (fgets(buf, sizeof buf, p)) *output += buf;
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A walk around (f0, s0) of a walker with true length 0.28 + 0.1 f + 0.12 s; returns its distance.
double writeWalk(const std::string& path, double f0, double s0, int n, std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, 0.05);
  std::ofstream o(path);
  o << "t,frequency,strength,vertical_p2p\n";
  double distance = 0.0, t = 0.0;
  for (int i = 0; i < n; ++i) {
    const double f = f0 + noise(*rng), s = s0 + noise(*rng);
    t += 1.0 / f;
    o << t << ',' << f << ',' << s << ",4.0\n";
    distance += 0.28 + 0.1 * f + 0.12 * s;
  }
  return distance;
}

}  // namespace

TEST(TuneTool, HelpAndBadArguments) {
  std::string out;
  EXPECT_EQ(run("--help", &out), 0);
  EXPECT_NE(out.find("usage: pdr_tune_step_length"), std::string::npos);
  EXPECT_EQ(run("--out x.yaml", &out), 2);
  EXPECT_NE(out.find("at least one --walk"), std::string::npos) << out;
  EXPECT_EQ(run("--walk a.csv --out x.yaml", &out), 2);
  EXPECT_NE(out.find("is not FILE:DISTANCE"), std::string::npos) << out;
  EXPECT_EQ(run("--walk a.csv:-3 --out x.yaml", &out), 2);
  EXPECT_EQ(run("--walk rec.bag:15 --out x.yaml", &out), 2);
  EXPECT_NE(out.find("bag input is not supported yet"), std::string::npos) << out;
  EXPECT_EQ(run("--walk a.csv:10 --out x.yaml --frobnicate", &out), 2);
  EXPECT_EQ(run("--walk /nonexistent.csv:10 --out x.yaml", &out), 1);
  EXPECT_NE(out.find("/nonexistent.csv: cannot open"), std::string::npos) << out;
}

TEST(TuneTool, TunesAndWritesALoadableBase) {
  std::mt19937 rng(3);
  const std::string dir = ::testing::TempDir();
  std::string args;
  const double points[][2] = {{1.4, 0.5}, {1.7, 0.8}, {2.0, 1.1}, {2.3, 1.4}};
  int i = 0;
  for (const auto& p : points) {
    const std::string path = dir + "/walk" + std::to_string(i++) + ".csv";
    const double d = writeWalk(path, p[0], p[1], 40, &rng);
    args += " --walk " + path + ":" + std::to_string(d);
  }
  const std::string out_path = dir + "/me.yaml";
  std::string out;
  ASSERT_EQ(run(args + " --out " + out_path, &out), 0) << out;
  EXPECT_NE(out.find("RMS distance error: before"), std::string::npos) << out;
  std::printf("%s", out.c_str());
  const RuleBase tuned = loadRuleBase(out_path);
  EXPECT_EQ(tuned.name, "default_adult_tuned");
  // The tool's "after" column is what the written base gives.
  std::vector<Walk> walks;
  for (int k = 0; k < 4; ++k) {
    walks.push_back(readStepsCsv(dir + "/walk" + std::to_string(k) + ".csv", 1.0));
  }
  const double before = evaluateWalks(loadRuleBase(PDR_FUZZY_DEFAULT_BASE), walks)[0].estimated;
  const double after = evaluateWalks(tuned, walks)[0].estimated;
  EXPECT_NE(before, after);
  // A baseline: Weinberg's K fitted and written as node parameters.
  ASSERT_EQ(run(args + " --model weinberg --out " + dir + "/weinberg.yaml", &out), 0) << out;
  EXPECT_NE(out.find("fitted weinberg_k = "), std::string::npos) << out;
  std::ifstream params(dir + "/weinberg.yaml");
  std::string text((std::istreambuf_iterator<char>(params)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("model: weinberg\nweinberg_k: "), std::string::npos) << text;
  EXPECT_EQ(run(args + " --model weinberg --per-cell --out x.yaml", &out), 2);
  EXPECT_EQ(run(args + " --model height --out x.yaml", &out), 2);
  EXPECT_NE(out.find("needs --walker-height"), std::string::npos) << out;
  // FLL output too.
  ASSERT_EQ(run(args + " --per-cell --out " + dir + "/me.fll", &out), 0) << out;
  EXPECT_NO_THROW(loadRuleBase(dir + "/me.fll"));
}
