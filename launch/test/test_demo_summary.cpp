// pdr_demo_summary on bags it cannot read: exit 1 with the option and the file named (rosbag's
// own messages, "Error reading version line", name neither).
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace {

namespace fs = std::filesystem;

struct ToolRun {
  int status;
  std::string output;
};

ToolRun runTool(const std::string& args) {
  ToolRun r{-1, ""};
  std::unique_ptr<FILE, int (*)(FILE*)> p(
      popen((std::string(PDR_DEMO_SUMMARY_EXE) + " " + args + " 2>&1").c_str(), "r"), pclose);
  char buf[512];
  while (fgets(buf, sizeof buf, p.get())) r.output += buf;
  const int raw = pclose(p.release());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

TEST(DemoSummary, AnUnreadableBagIsNamedWithItsOption) {
  const fs::path dir = fs::temp_directory_path() / "pdr_demo_summary_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string empty = (dir / "empty.bag").string();
  const std::string cut = (dir / "cut.bag").string();
  std::ofstream(empty).close();
  std::ofstream(cut) << "#ROSBAG V2.0\n";  // the version line, then nothing
  const std::string out = " --out " + dir.string();
  ToolRun r = runTool("--result " + empty + " --truth " + cut + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--result " + empty + ": cannot read the bag"), std::string::npos)
      << r.output;
  r = runTool("--result " + cut + " --truth " + empty + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--result " + cut + ": cannot read the bag"), std::string::npos)
      << r.output;
  // A readable result bag (with no messages): the truth bag is the one named.
  const std::string valid = (dir / "valid.bag").string();
  rosbag::Bag(valid, rosbag::bagmode::Write).close();
  r = runTool("--result " + valid + " --truth " + cut + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--truth " + cut + ": cannot read the bag"), std::string::npos)
      << r.output;
  fs::remove_all(dir);
}

}  // namespace
