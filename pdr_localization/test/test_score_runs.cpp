// ./pdr score-runs (pdr_score_runs) as a process on errors.csv files written by hand, whose pooled
// figures are worked out by hand below; bad files and folders are named with the line and the
// column. (On a real pdr_offline run: test_offline_scoring.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tool_run.h"

namespace {

namespace fs = std::filesystem;
using pdr_localization::testing::runTool;
using pdr_localization::testing::ToolRun;

ToolRun scoreRuns(const std::string& args) { return runTool(PDR_SCORE_RUNS_EXE, args); }

void write(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
}

// Walk a: with --smooth, errors 1, 2, 3 m, the oracle's 0.5 m each, the smoothed 1 m each, and a
// fourth point not scored. Walk b: errors 4 and 10 m, no smoothed track, no oracle (NaN).
std::string twoWalks() {
  const std::string runs = ::testing::TempDir() + "score_runs/runs";
  fs::remove_all(runs);
  write(runs + "/a/errors.csv",
        "t,x,y,scored,estimate_x,estimate_y,error,oracle_error,smoothed_x,smoothed_y,"
        "smoothed_error\n"
        "1,0,0,1,0,0,1,0.5,0,0,1\n"
        "2,0,0,1,0,0,2,0.5,0,0,1\n"
        "3,0,0,1,0,0,3,0.5,0,0,1\n"
        "4,0,0,0,nan,nan,nan,nan,nan,nan,nan\n");
  write(runs + "/b/errors.csv",
        "t,x,y,scored,estimate_x,estimate_y,error,oracle_error\n"
        "1,0,0,1,0,0,4,nan\n"
        "2,0,0,1,0,0,10,-nan\n");
  return runs;
}

// Pooled: 1, 2, 3, 4, 10 m: median 3, p90 at 0.9 * 4 = 3.6 between 4 and 10: 7.6, max 10; the
// walks' medians 2 and 7: 4.5. The oracle and the smoothed track are walk a's alone.
TEST(ScoreRuns, PoolsEachEstimateOverTheWalksThatHaveIt) {
  const std::string runs = twoWalks();
  for (const std::string& args : {runs, runs + "/a " + runs + "/b"}) {
    const ToolRun r = scoreRuns(args);
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("2 walks, 6 surveyed points after their starts, 1 not scored (more than "
                         "1 s outside their recording's time span): " +
                         runs + "/a (1)\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("estimate (poses.csv): 2 walks, 5 points: median 3.00 m, p90 7.60 m, "
                         "max 10.00 m; median of the walks' medians 4.50 m\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("oracle dead reckoning: 1 walk, 3 points: median 0.50 m, p90 0.50 m, "
                         "max 0.50 m; median of the walks' medians 0.50 m\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("smoothed (smoothed.csv): 1 walk, 3 points: median 1.00 m, p90 1.00 m, "
                         "max 1.00 m; median of the walks' medians 1.00 m\n"),
              std::string::npos)
        << r.out;
  }
  // Walk b alone: no smoothed line, no oracle line.
  const ToolRun b = scoreRuns(runs + "/b");
  ASSERT_EQ(b.status, 0) << b.out;
  EXPECT_NE(b.out.find("1 walk, 2 surveyed points after their starts, 0 not scored\n"),
            std::string::npos)
      << b.out;
  EXPECT_NE(b.out.find("estimate (poses.csv): 1 walk, 2 points: median 7.00 m, p90 9.40 m, max "
                       "10.00 m; median of the walks' medians 7.00 m\n"),
            std::string::npos)
      << b.out;
  EXPECT_EQ(b.out.find("oracle"), std::string::npos) << b.out;
  EXPECT_EQ(b.out.find("smoothed"), std::string::npos) << b.out;
}

// A bad value, a bad scored flag, NaN where a scored row needs a number, a missing column (an
// errors.csv of before the span rule had in_span), a folder without errors.csv, a folder given
// twice: exit 1 naming the file (and line and column) or the folder. No folder: exit 2.
TEST(ScoreRuns, BadFilesAndFoldersAreNamed) {
  struct Case {
    std::string b, message;  // walk b's errors.csv, what the error says
  };
  const std::string header = "t,x,y,scored,estimate_x,estimate_y,error,oracle_error\n";
  const Case cases[] = {
      {header + "1,0,0,1,0,0,4,1\n2,0,0,1,0,0,abc,1\n",
       "b/errors.csv: line 3, column 'error': 'abc' is not a finite number"},
      {header + "1,0,0,2,0,0,4,1\n", "b/errors.csv: line 2, column 'scored': '2' is not 0 or 1"},
      {header + "1,0,0,1,0,0,nan,nan\n",
       "b/errors.csv: line 2, column 'error': nan in a scored row"},
      {header + "1,0,0,1,0,0,4,1\n2,0,0,1,0,0,4,nan\n",
       "b/errors.csv: line 3, column 'oracle_error': nan in a scored row where other scored rows "
       "have a value"},
      {header + "1,0,0,1,0,0,-4,1\n", "b/errors.csv: line 2, column 'error': '-4' is negative"},
      {header + "1,0,0,1,0,0,4\n", "b/errors.csv: line 2: 7 values, the header has 8 columns"},
      {"t,x,y,in_span,estimate_x,estimate_y,error,oracle_error\n1,0,0,1,0,0,4,1\n",
       "b/errors.csv: line 1: missing column 'scored'"},
  };
  for (const Case& c : cases) {
    const std::string runs = twoWalks();
    write(runs + "/b/errors.csv", c.b);
    const ToolRun r = scoreRuns(runs);
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("pdr_score_runs: " + runs + "/" + c.message), std::string::npos) << r.out;
  }
  const std::string runs = twoWalks();
  fs::create_directories(runs + "/c");
  ToolRun r = scoreRuns(runs);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("pdr_score_runs: " + runs + "/c: no errors.csv"), std::string::npos)
      << r.out;
  fs::remove_all(runs + "/c");
  r = scoreRuns(runs + "/a " + runs + "/../runs/a");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("given twice"), std::string::npos) << r.out;
  r = scoreRuns(runs + "/none");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find(runs + "/none: no such folder"), std::string::npos) << r.out;
  EXPECT_EQ(scoreRuns("").status, 2);
  EXPECT_EQ(scoreRuns("--bins 3 " + runs).status, 2);
}

}  // namespace
