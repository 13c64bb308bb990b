// pdr_simulate as a process: outputs that would overwrite an input or each other are refused;
// their folders are created.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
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

// --out and --truth in folders that are not there: "cannot write the bag: Error opening file"
// and "cannot open for writing" (exit 1); they are created, as ./pdr offline --out DIR is.
TEST(SimulateTool, TheOutputsFoldersAreCreated) {
  const std::string dir = ::testing::TempDir() + "pdr_simulate_folders";
  std::filesystem::remove_all(dir);
  const std::string bag = dir + "/new/bag/walk.bag", truth = dir + "/other/truth/steps.csv";
  std::string out;
  ASSERT_EQ(run("--scenario straight_60cm --out " + bag + " --truth " + truth, &out), 0) << out;
  EXPECT_EQ(text(bag).rfind("#ROSBAG V2.0\n", 0), 0u);
  const std::string csv = text(truth);
  EXPECT_EQ(csv.rfind("t,length,heading,x,y,z\n", 0), 0u) << csv;
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 10) << csv;  // the walk's steps
  // A folder that cannot be made (under a file) is named.
  std::ofstream(dir + "/file") << "x";
  EXPECT_EQ(run("--scenario straight_60cm --out " + dir + "/file/walk.bag", &out), 1);
  EXPECT_EQ(out, "pdr simulate: " + dir + "/file: cannot create the folder (Not a directory)\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
