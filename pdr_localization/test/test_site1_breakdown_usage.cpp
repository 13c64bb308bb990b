// site1_breakdown's command line (the tool as a process): --help / -h print the usage, one line
// per option, and exit 0; every option its source reads is in the usage and taken; an unknown
// option or a bad value exits 2 naming it. --track-dir's folder is created.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "tool_run.h"

using pdr_localization::testing::runTool;
using pdr_localization::testing::ToolRun;

namespace {

const std::string kExe = PDR_SITE1_BREAKDOWN_EXE;
// A dataset folder that is not there: a run whose arguments pass fails on it (exit 1).
const std::string kNoDataset = "/nonexistent/site1-breakdown-dataset";

// The options the usage lists: "  --name [VALUE]  text" -> name, whether it takes a value.
std::map<std::string, bool> usageOptions(const std::string& usage) {
  std::map<std::string, bool> options;
  std::istringstream in(usage);
  const std::regex line(R"(^  (--[a-z0-9-]+)( [^ ]+)? {2,}\S.*$)");
  std::smatch m;
  for (std::string l; std::getline(in, l);)
    if (std::regex_match(l, m, line)) options[m[1]] = m[2].matched;
  return options;
}

}  // namespace

TEST(Site1BreakdownUsage, HelpPrintsTheUsageAndExitsZero) {
  for (const char* help : {"--help", "-h"}) {
    const ToolRun run = runTool(kExe, help);
    EXPECT_EQ(run.status, 0) << help << ":\n" << run.out;
    EXPECT_EQ(run.out.rfind("usage: site1_breakdown DATASET_DIR", 0), 0u) << run.out;
    EXPECT_EQ(run.out.find("cannot open folder"), std::string::npos) << run.out;
  }
  // After the dataset and other options too.
  const ToolRun late = runTool(kExe, kNoDataset + " --filter --help");
  EXPECT_EQ(late.status, 0) << late.out;
  EXPECT_EQ(late.out.rfind("usage: site1_breakdown", 0), 0u) << late.out;
}

TEST(Site1BreakdownUsage, EveryOptionTheSourceReadsIsListedAndTaken) {
  const std::map<std::string, bool> listed = usageOptions(runTool(kExe, "--help").out);
  // The options the breakdown's source compares its arguments with ("--name" literals).
  std::ifstream src(PDR_SITE1_BREAKDOWN_SOURCE);
  ASSERT_TRUE(src) << PDR_SITE1_BREAKDOWN_SOURCE;
  std::stringstream text;
  text << src.rdbuf();
  const std::string code = text.str();
  const std::regex literal(R"re("(--[a-z0-9-]+)")re");
  std::set<std::string> read;
  for (std::sregex_iterator it(code.begin(), code.end(), literal), end; it != end; ++it)
    read.insert((*it)[1]);
  ASSERT_GT(read.size(), 40u);  // the regex finds them
  for (const std::string& o : read) EXPECT_EQ(listed.count(o), 1u) << o << " is not in the usage";
  for (const auto& [o, takes_value] : listed) {
    EXPECT_EQ(read.count(o), 1u) << o << " is in the usage but not read";
    // Taken: the run goes on to the missing dataset (exit 1), not the arguments' exit 2.
    const ToolRun run = runTool(kExe, kNoDataset + " " + o + (takes_value ? " 1" : ""));
    EXPECT_EQ(run.status, 1) << o << ":\n" << run.out;
    EXPECT_EQ(run.out.find("(see --help)"), std::string::npos) << o << ":\n" << run.out;
  }
}

// --track-dir in a folder that was not there wrote nothing and said nothing (exit 0): the folder
// is created, one track per walk the filter ran. Skips without the dataset.
TEST(Site1BreakdownUsage, TrackDirIsCreated) {
  const std::string site = std::string(PDR_DATASETS_DIR) + "/indoor-location-site1-f1";
  std::ifstream map(site + "/map.yaml");
  if (!map) GTEST_SKIP() << site << " is absent";
  const std::string dir = ::testing::TempDir() + "site1_breakdown_tracks";
  std::filesystem::remove_all(dir);
  const ToolRun run =
      runTool(kExe, site + " --filter --quiet --particles 500 --track-dir " + dir + "/new/tracks");
  ASSERT_EQ(run.status, 0) << run.out;
  std::size_t tracks = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/new/tracks")) {
    ++tracks;
    std::ifstream in(e.path());
    std::string first;
    std::getline(in, first);
    double t, x, y;
    EXPECT_EQ(std::sscanf(first.c_str(), "%lf,%lf,%lf", &t, &x, &y), 3) << e.path();
  }
  // At most one per surveyed walk (a walk with fewer than 2 steps is not run).
  std::size_t walks = 0;
  for (const auto& e : std::filesystem::directory_iterator(site + "/traces"))
    walks += e.path().string().find(".waypoints.csv") != std::string::npos;
  EXPECT_GT(tracks, 0u);
  EXPECT_LE(tracks, walks);
  std::filesystem::remove_all(dir);
}

TEST(Site1BreakdownUsage, BadArgumentsExitTwoNamingThem) {
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {kNoDataset + " --bogus", "site1_breakdown: unknown option '--bogus' (see --help)\n"},
      {kNoDataset + " --filter extra",
       "site1_breakdown: unexpected argument 'extra' (see --help)\n"},
      {kNoDataset + " --particles 12abc",
       "site1_breakdown: --particles: '12abc' is not a whole number in [1, 10000000] (see "
       "--help)\n"},
      {kNoDataset + " --mag-obs", "site1_breakdown: --mag-obs needs a value (see --help)\n"},
      {kNoDataset + " --seed 1 --seed 2",
       "site1_breakdown: --seed is given twice ('1', then '2') (see --help)\n"},
      {"--filter " + kNoDataset,
       "site1_breakdown: the first argument is DATASET_DIR, not --filter (see --help)\n"},
      {"", "site1_breakdown: name the DATASET_DIR (see --help)\n"},
  };
  for (const Case& c : cases) {
    const ToolRun run = runTool(kExe, c.args);
    EXPECT_EQ(run.status, 2) << c.args << ":\n" << run.out;
    EXPECT_EQ(run.out, c.message) << c.args;
  }
}
