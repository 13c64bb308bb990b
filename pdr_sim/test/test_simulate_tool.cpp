// pdr_simulate as a process: outputs that would overwrite an input or each other are refused.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

int run(const std::string& args, std::string* output) {
  const std::string cmd = std::string(PDR_SIMULATE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[512];
  output->clear();
  while (fgets(buf, sizeof buf, p)) *output += buf;
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// --truth naming the --out bag wrote the truth CSV over the bag ("wrote walk.bag and walk.bag",
// status 0, no bag left); --out naming the scenario file wrote the bag over it.
TEST(SimulateTool, AnOutputOverAnInputOrTheOtherOutputIsRefused) {
  const std::string dir = ::testing::TempDir() + "pdr_simulate_tool";
  std::filesystem::create_directories(dir);
  const std::string bag = dir + "/walk.bag";
  std::string out;
  EXPECT_EQ(run("--scenario straight_60cm --out " + bag + " --truth " + dir + "/./walk.bag", &out),
            2);
  EXPECT_NE(out.find("--out '" + bag + "' and --truth '" + dir + "/./walk.bag' are one file"),
            std::string::npos)
      << out;
  EXPECT_FALSE(std::filesystem::exists(bag));
  const std::string scenario = dir + "/walk.yaml";
  const std::string yaml = "name: walk\nstart: [0, 0]\nroute:\n  - {to: [5, 0]}\n";
  std::ofstream(scenario) << yaml;
  EXPECT_EQ(run("--scenario " + scenario + " --out " + scenario, &out), 2);
  EXPECT_NE(out.find("--out '" + scenario + "' would overwrite the input '" + scenario + "'"),
            std::string::npos)
      << out;
  EXPECT_EQ(text(scenario), yaml);
  EXPECT_EQ(
      run("--scenario " + scenario + " --out " + bag + " --truth " + dir + "/truth.csv", &out), 0)
      << out;
  std::filesystem::remove_all(dir);
}

}  // namespace
