// The evaluation harness: CSV readers, track interpolation, the oracle dead reckoning, percentiles,
// and pdr_localize_trace end to end on a synthetic corridor.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "fixtures.h"
#include "pdr_localization/io/csv_io.h"
#include "pdr_localization/io/map_io.h"
#include "pdr_localization/trace_evaluation.h"
#include "synthetic_maps.h"

namespace pdr_localization {
namespace {

using testing::TempDir;
using testing::writeText;

template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const io::MapError& e) {
    return e.what();
  }
  return "";
}

TEST(TraceEvaluation, StepCsvColumnsByNameAndErrorsWithLineAndColumn) {
  TempDir dir;
  writeText(dir.file("s.csv"),
            "heading,t,length,heading_variance\n0.5,1.0,0.7,0.01\n-1,2.0,0.6,0\n");
  const auto steps = io::readStepCsv(dir.file("s.csv"));
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_DOUBLE_EQ(steps[0].t, 1.0);
  EXPECT_DOUBLE_EQ(steps[0].length, 0.7);
  EXPECT_DOUBLE_EQ(steps[0].heading, 0.5);
  EXPECT_DOUBLE_EQ(steps[0].heading_variance, 0.01);
  EXPECT_DOUBLE_EQ(steps[0].length_variance, 0.0);  // absent column
  writeText(dir.file("bad.csv"), "t,length,heading\n1,0.7,0\n2,x,0\n");
  std::string e = errorOf([&] { io::readStepCsv(dir.file("bad.csv")); });
  EXPECT_NE(e.find("bad.csv: line 3, column 'length'"), std::string::npos) << e;
  writeText(dir.file("miss.csv"), "t,length\n1,0.7\n");
  e = errorOf([&] { io::readStepCsv(dir.file("miss.csv")); });
  EXPECT_NE(e.find("missing column 'heading'"), std::string::npos) << e;
  // A row wider or narrower than the header (a decimal comma: "0,7") was read as far as the
  // named columns go, the values shifted.
  writeText(dir.file("wide.csv"), "t,length,heading\n1,0.7,0\n2,0,7,0\n");
  e = errorOf([&] { io::readStepCsv(dir.file("wide.csv")); });
  EXPECT_EQ(e, dir.file("wide.csv") + ": line 3: 4 values, the header has 3 columns") << e;
  writeText(dir.file("narrow.csv"), "t,x,y,note\n1,0.5,0.25,door\n2,0.75,0.5");
  e = errorOf([&] { io::readWaypointCsv(dir.file("narrow.csv")); });
  EXPECT_EQ(e, dir.file("narrow.csv") +
                   ": line 3: 3 values, the header has 4 columns (the last line, without a line "
                   "end: is the file cut short?)")
      << e;
  writeText(dir.file("back.csv"), "t,length,heading\n2,0.7,0\n1,0.7,0\n");
  e = errorOf([&] { io::readStepCsv(dir.file("back.csv")); });
  EXPECT_NE(e.find("line 3: t goes backwards"), std::string::npos) << e;
  EXPECT_NE(errorOf([&] { io::readWaypointCsv(dir.file("absent.csv")); }).find("absent.csv"),
            std::string::npos);
}

// A step or waypoint CSV cut inside its last number (the last line without a line end): a
// malformed remnant ("1e", "-", "1.") is an error naming the file, line and column and saying
// the line had no end; a well-formed one is read (a cut cannot be told from a whole number
// then). "1." and hexadecimal, which std::strtod takes, are refused on any line.
TEST(TraceEvaluation, CsvCutInsideItsLastNumber) {
  TempDir dir;
  for (const char* cut : {"1e", "1e+", "-", "1.", "."}) {
    writeText(dir.file("cut.csv"), std::string("t,x,y\n1,0.5,0.25\n2,0.75,") + cut);
    const std::string e = errorOf([&] { io::readWaypointCsv(dir.file("cut.csv")); });
    EXPECT_EQ(e, dir.file("cut.csv") + ": line 3, column 'y': '" + cut +
                     "' is not a finite number (the last line, without a line end: is the file "
                     "cut short?)")
        << cut;
  }
  for (const char* odd : {"1.", "0x1p1"}) {
    writeText(dir.file("odd.csv"), std::string("t,length,heading\n1,") + odd + ",0\n2,0.7,0\n");
    const std::string e = errorOf([&] { io::readStepCsv(dir.file("odd.csv")); });
    EXPECT_EQ(
        e, dir.file("odd.csv") + ": line 2, column 'length': '" + odd + "' is not a finite number")
        << odd;
  }
  writeText(dir.file("whole.csv"), "t,x,y\n1,0.5,0.25\n2,0.75,0.12");
  const auto wps = io::readWaypointCsv(dir.file("whole.csv"));
  ASSERT_EQ(wps.size(), 2u);
  EXPECT_DOUBLE_EQ(wps[1].y, 0.12);
}

// A binary value (a gzip's bytes where a number belongs) is quoted with its bytes escaped, not
// put raw on the terminal.
TEST(TraceEvaluation, BinaryCellIsQuotedPrintably) {
  TempDir dir;
  writeText(dir.file("bin.csv"), std::string("t,length,heading\n1,\x1f\x8b\x08\x00\xff,0\n", 27));
  const std::string e = errorOf([&] { io::readStepCsv(dir.file("bin.csv")); });
  EXPECT_EQ(e, dir.file("bin.csv") +
                   ": line 2, column 'length': '\\x1f\\x8b\\x08\\x00\\xff' is not a finite number");
}

// A column named twice is refused (which one holds the values?); a byte-order mark before the
// header (a spreadsheet's "CSV UTF-8") is not part of the first name; a folder is named as one.
TEST(TraceEvaluation, CsvHeaderWithARepeatedColumnABomOrAFolder) {
  TempDir dir;
  writeText(dir.file("twice.csv"), "t,length,heading,length\n1,0.7,0,0.8\n");
  std::string e = errorOf([&] { io::readStepCsv(dir.file("twice.csv")); });
  EXPECT_NE(e.find("twice.csv: line 1: column 'length' appears twice"), std::string::npos) << e;
  writeText(dir.file("bom.csv"), "\xEF\xBB\xBFt,x,y\r\n0,1,2\r\n1,3,4\r\n");
  const auto wps = io::readWaypointCsv(dir.file("bom.csv"));
  ASSERT_EQ(wps.size(), 2u);
  EXPECT_DOUBLE_EQ(wps[1].t, 1.0);
  EXPECT_DOUBLE_EQ(wps[1].y, 4.0);
  e = errorOf([&] { io::readWaypointCsv(dir.path()); });
  EXPECT_NE(e.find(dir.path() + ": is a folder, not a file"), std::string::npos) << e;
}

TEST(TraceEvaluation, TraceIdsAreTheSortedStemsOfTheFilesWithTheSuffix) {
  TempDir dir;
  for (const char* name : {"b2.waypoints.csv", "a1.waypoints.csv", "a1.imu.csv", "notes.txt",
                           ".waypoints.csv", "c3.waypoints.csv.bak"})
    writeText(dir.file(name), "t,x,y\n");
  EXPECT_EQ(io::listTraceIds(dir.path(), ".waypoints.csv"), (std::vector<std::string>{"a1", "b2"}));
  EXPECT_EQ(io::listTraceIds(dir.path(), ".imu.csv"), std::vector<std::string>{"a1"});
  const std::string e = errorOf([&] { io::listTraceIds(dir.file("absent"), ".imu.csv"); });
  EXPECT_NE(e.find(dir.file("absent") + ": cannot open folder"), std::string::npos) << e;
}

TEST(TraceEvaluation, InterpolationAndPercentiles) {
  const std::vector<TrackPoint> track{{0.0, 0.0, 0.0}, {2.0, 4.0, 2.0}, {3.0, 4.0, 3.0}};
  EXPECT_TRUE(interpolateTrack(track, 1.0).isApprox(Eigen::Vector2d(2.0, 1.0)));
  EXPECT_TRUE(interpolateTrack(track, 2.5).isApprox(Eigen::Vector2d(4.0, 2.5)));
  EXPECT_TRUE(interpolateTrack(track, -1.0).isApprox(Eigen::Vector2d(0.0, 0.0)));
  EXPECT_TRUE(interpolateTrack(track, 9.0).isApprox(Eigen::Vector2d(4.0, 3.0)));
  EXPECT_DOUBLE_EQ(percentile({3.0, 1.0, 2.0, 4.0}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(percentile({3.0, 1.0, 2.0, 4.0}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(percentile({5.0}, 0.9), 5.0);
}

TEST(TraceEvaluation, TrackScaleIsTheLeastSquaresSimilarityScale) {
  // The L walk of 15 m (10 east, 5 north) reported as 0.8 of its length in a frame rotated by
  // 0.4 rad: the scale is 1 / 0.8 whatever the rotation.
  std::vector<Waypoint> wps{{0.0, 1.0, 1.0}, {10.0, 11.0, 1.0}, {15.0, 11.0, 6.0}};
  std::vector<StepInput> steps;
  for (int k = 1; k <= 20; ++k) steps.push_back({0.5 * k, 0.4, 0.0, 0.4, 0.0});
  for (int k = 1; k <= 10; ++k) steps.push_back({10.0 + 0.5 * k, 0.4, 0.0, M_PI / 2 + 0.4, 0.0});
  EXPECT_NEAR(trackScale(steps, wps), 1.25, 1e-9);
  // Hand-checked uneven case: the track reaches (4, 0) and (8, 0) where the waypoints are (5, 0)
  // and (10, 2): (4 * 5 + 8 * 10, 8 * 2) / (16 + 64) -> |(100, 16)| / 80.
  std::vector<Waypoint> w2{{0.0, 0.0, 0.0}, {4.0, 5.0, 0.0}, {8.0, 10.0, 2.0}};
  std::vector<StepInput> s2;
  for (int k = 1; k <= 8; ++k) s2.push_back({1.0 * k, 1.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(trackScale(s2, w2), std::hypot(100.0, 16.0) / 80.0, 1e-12);
  EXPECT_TRUE(std::isnan(trackScale({}, w2)));
}

TEST(TraceEvaluation, OracleFindsTheRotationOfTheHeadingFrame) {
  // An L walk reported in a frame rotated by -0.7 rad: the oracle rotates it back.
  std::vector<Waypoint> wps{{0.0, 1.0, 1.0}, {10.0, 11.0, 1.0}, {15.0, 11.0, 6.0}};
  std::vector<StepInput> steps;
  for (int k = 1; k <= 20; ++k) steps.push_back({0.5 * k, 0.5, 0.0, -0.7, 0.0});
  for (int k = 1; k <= 10; ++k) steps.push_back({10.0 + 0.5 * k, 0.5, 0.0, M_PI / 2 - 0.7, 0.0});
  double rotation = 0.0;
  const auto errors = oracleDeadReckoningErrors(steps, wps, &rotation);
  EXPECT_NEAR(rotation, 0.7, M_PI / 720 + 1e-9);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_LT(errors[0], 0.05);
  EXPECT_LT(errors[1], 0.1);
}

TEST(TraceEvaluation, SmoothedTrackIsDatedByTheStepsAndLeavesTheFilterUnchanged) {
  // An L corridor (east y in [0, 2] to x = 12, then north x in [10, 12]) walked from (1, 1) with
  // the heading unknown, the reported frame rotated by -0.7 rad; waypoints at the corner and the
  // end. keep_lineage adds the smoothed track (one point per step, at the steps' times) without
  // changing the filter's own errors.
  const OccupancyGrid g = testing::rectangles(13, 13, 0.1, {{0, 0, 12, 2}, {10, 0, 12, 12}});
  auto constraint = std::make_shared<WallConstraint>(testing::wallMap(g));
  std::vector<Waypoint> wps{{0.0, 1.0, 1.0}, {7.0, 10.8, 1.0}, {12.0, 10.8, 8.0}};
  std::vector<StepInput> steps;
  for (int k = 1; k <= 14; ++k) steps.push_back({0.5 * k, 0.7, 0.0025, -0.7, 0.0025});
  for (int k = 1; k <= 10; ++k)
    steps.push_back({7.0 + 0.5 * k, 0.7, 0.0025, M_PI / 2 - 0.7, 0.0025});
  ParticleFilterConfig plain;
  plain.max_particles = 3000;
  plain.initial_scale_sigma = 0.03;
  ParticleFilterConfig lineage = plain;
  lineage.keep_lineage = true;
  const auto a = evaluateTrace(steps, wps, constraint, plain, StepMotionConfig(), 3, 0.2);
  const auto b = evaluateTrace(steps, wps, constraint, lineage, StepMotionConfig(), 3, 0.2);
  EXPECT_TRUE(a.smoothed_track.empty());
  EXPECT_TRUE(a.smoothed_errors.empty());
  ASSERT_EQ(a.filter_errors.size(), b.filter_errors.size());
  for (std::size_t k = 0; k < a.filter_errors.size(); ++k)
    EXPECT_EQ(a.filter_errors[k], b.filter_errors[k]);
  ASSERT_EQ(b.smoothed_track.size(), b.filter_track.size());
  for (std::size_t k = 0; k < b.smoothed_track.size(); ++k)
    EXPECT_EQ(b.smoothed_track[k].t, b.filter_track[k].t);
  EXPECT_EQ(b.smoothed_track.front().t, wps.front().t);
  ASSERT_EQ(b.smoothed_errors.size(), 2u);
  // The turn settles the heading: within 1 m of the corner and the end (3 % scale spread over
  // 17 m walked, the corridors 2 m wide).
  EXPECT_LT(b.smoothed_errors[0], 1.0);
  EXPECT_LT(b.smoothed_errors[1], 1.0);
}

TEST(TraceEvaluation, LocalizeTraceToolRunsOnACorridor) {
  TempDir dir;
  // 30 x 4 m corridor free for y in [1, 3].
  const OccupancyGrid g = testing::rectangles(30.0, 4.0, 0.1, {{0.0, 1.0, 30.0, 3.0}});
  io::writePgm(dir.file("c.pgm"), io::gridToImage(g));
  MapMetadata meta;
  meta.image = "c.pgm";
  meta.resolution = 0.1;
  io::writeMapYaml(dir.file("c.yaml"), meta);
  std::ostringstream steps;
  steps << "t,length,heading\n";
  for (int k = 1; k <= 30; ++k) steps << 0.5 * k << ",0.7,1.0\n";  // frame rotated by +1 rad
  writeText(dir.file("s.csv"), steps.str());
  writeText(dir.file("w.csv"), "t,x,y\n0,2,2\n7.5,12.5,2\n15,23,2\n");
  const std::string exe = std::string(PDR_LOCALIZE_TRACE_EXE);
  const std::string cmd = exe + " --map " + dir.file("c.yaml") + " --steps " + dir.file("s.csv") +
                          " --waypoints " + dir.file("w.csv") + " --particles 2000 --out " +
                          dir.file("poses.csv") + " > " + dir.file("out.txt");
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream out(dir.file("out.txt"));
  const std::string text((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("all: 2 waypoints"), std::string::npos) << text;
  std::ifstream poses(dir.file("poses.csv"));
  std::string line;
  int rows = 0;
  double x = 0.0, y = 0.0;
  std::getline(poses, line);
  while (std::getline(poses, line)) {
    ++rows;
    std::sscanf(line.c_str(), "%*f,%lf,%lf", &x, &y);
  }
  EXPECT_EQ(rows, 31);
  EXPECT_NEAR(x, 23.0, 1.5);  // the heading was learnt: east along the corridor
  EXPECT_NEAR(y, 2.0, 1.0);
  // --out in a folder that is not there ("poses.csv: cannot create file", exit 1, after the
  // run): the folder is created, the track the same (same seed).
  ASSERT_EQ(std::system((exe + " --map " + dir.file("c.yaml") + " --steps " + dir.file("s.csv") +
                         " --waypoints " + dir.file("w.csv") + " --particles 2000 --out " +
                         dir.file("new/track/poses.csv") + " > /dev/null")
                            .c_str()),
            0);
  const auto textOf = [](const std::string& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(textOf(dir.file("new/track/poses.csv")), textOf(dir.file("poses.csv")));
  // One trace with a single waypoint has nothing to score: an input error, not a run that
  // skips it and exits 0.
  writeText(dir.file("w1.csv"), "t,x,y\n0,2,2\n");
  const int one = std::system((exe + " --map " + dir.file("c.yaml") + " --steps " +
                               dir.file("s.csv") + " --waypoints " + dir.file("w1.csv") + " 2> " +
                               dir.file("err.txt") + " > /dev/null")
                                  .c_str());
  EXPECT_EQ(WEXITSTATUS(one), 1);
  std::ifstream err(dir.file("err.txt"));
  const std::string err_text((std::istreambuf_iterator<char>(err)),
                             std::istreambuf_iterator<char>());
  EXPECT_NE(err_text.find("w1.csv: fewer than 2 waypoints"), std::string::npos) << err_text;
  // Without a map (a Vicon track, no floor plan): dead reckoning alone, rotated about the first
  // waypoint by the oracle's best rotation: -1 rad (the steps' frame is turned by +1 rad).
  const std::string nomap = exe + " --steps " + dir.file("s.csv") + " --waypoints " +
                            dir.file("w.csv") + " > " + dir.file("nomap.txt");
  ASSERT_EQ(std::system(nomap.c_str()), 0);
  std::ifstream nm(dir.file("nomap.txt"));
  const std::string nomap_text((std::istreambuf_iterator<char>(nm)),
                               std::istreambuf_iterator<char>());
  double rotation_deg = 0.0, median = -1.0;
  const std::size_t at = nomap_text.find("dead reckoning (oracle rotation ");
  ASSERT_NE(at, std::string::npos) << nomap_text;
  ASSERT_EQ(
      std::sscanf(nomap_text.c_str() + at, "dead reckoning (oracle rotation %lf deg) median %lf",
                  &rotation_deg, &median),
      2)
      << nomap_text;
  EXPECT_NEAR(rotation_deg, 360.0 - 180.0 / M_PI, 0.5) << nomap_text;
  EXPECT_LT(median, 0.1) << nomap_text;  // 21 m at 0.25 deg off at most: 0.09 m
  EXPECT_NE(nomap_text.find("all: 2 waypoints, dead reckoning (oracle heading)"), std::string::npos)
      << nomap_text;
  const int out_without_map = std::system((exe + " --steps " + dir.file("s.csv") + " --waypoints " +
                                           dir.file("w.csv") + " --out x.csv 2> /dev/null")
                                              .c_str());
  EXPECT_EQ(WEXITSTATUS(out_without_map), 2);
  EXPECT_NE(std::system((exe + " --map x.yaml 2> /dev/null").c_str()), 0);
  const int status = std::system((exe + " --bogus 2> /dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

}  // namespace
}  // namespace pdr_localization
