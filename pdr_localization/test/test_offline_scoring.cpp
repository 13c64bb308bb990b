// pdr_offline scored at surveyed waypoints (the executables as processes): waypoints placed on
// its own track offset or turned give exactly that offset or turn's error, and the oracle's
// figures equal pdr_localize_trace's on the same steps and waypoints; the recordings' own
// waypoints (an Indoor Location trace's TYPE_WAYPOINT, a GetSensorData logfile's POSI, an OxIOD
// sequence's Vicon track, a site-1 <id>.waypoints.csv) are read with the recording, as
// ./pdr import --waypoints-out extracts them; bad waypoint files and waypoints outside the
// recording are named. On a site-1 trace of the dataset (skipped when absent) the figures are
// printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../../pdr_fusion/test/synthetic_walk.h"
#include "csv_outputs.h"
#include "tool_run.h"

namespace {

using pdr_localization::testing::lines;
using pdr_localization::testing::runTool;
using pdr_localization::testing::table;
using pdr_localization::testing::ToolRun;

namespace fs = std::filesystem;

ToolRun offline(const std::string& args) { return runTool(PDR_OFFLINE_EXE, args); }

struct Point {
  double t, x, y;
};

// poses.csv's position at t, linear between its rows (the test's own interpolation).
Eigen::Vector2d poseAt(const std::vector<std::vector<double>>& poses, double t) {
  if (t <= poses.front()[0]) return {poses.front()[1], poses.front()[2]};
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const auto &a = poses[k - 1], &b = poses[k];
    if (t <= b[0]) {
      const double f = b[0] > a[0] ? (t - a[0]) / (b[0] - a[0]) : 1.0;
      return {a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])};
    }
  }
  return {poses.back()[1], poses.back()[2]};
}

void writeWaypoints(const std::string& path, const std::vector<Point>& points) {
  std::ofstream out(path);
  out << "t,x,y\n";
  char b[96];
  for (const Point& p : points) {
    std::snprintf(b, sizeof b, "%.17g,%.17g,%.17g\n", p.t, p.x, p.y);
    out << b;
  }
}

// A level waist walk with a quarter turn left after 8 s, headings from the gyro.
std::vector<pdr_fusion::ImuSample> turningWalk() {
  pdr_fusion::test::WalkSpec s;
  s.mount = Eigen::Quaterniond::Identity();
  s.turn_start = 8.0;
  s.turn_angle = M_PI / 2;
  return pdr_fusion::test::makeWalk(s);
}

std::string writeWalkCsv(const std::string& path, double t0) {
  std::ofstream out(path);
  out.precision(12);
  out << "t,ax,ay,az,gx,gy,gz\n";
  for (const auto& x : turningWalk())
    out << x.t + t0 << ',' << x.accel.x() << ',' << x.accel.y() << ',' << x.accel.z() << ','
        << x.gyro->x() << ',' << x.gyro->y() << ',' << x.gyro->z() << '\n';
  return path;
}

// The figures of the summary line that follow `label` ("... median 1.00 m, p90 1.00 m, max
// 1.00 m"), as text; "" when absent.
std::string figuresAfter(const std::string& text, const std::string& label) {
  const std::size_t at = text.find(label);
  if (at == std::string::npos) return "";
  const std::size_t m = text.find("median ", at);
  const std::size_t end = text.find(" m", text.find("max ", m));
  return text.substr(m, end + 2 - m);
}

// pdr_localize_trace's dead-reckoning line without a map: "(oracle rotation R deg) median A m
// p90 B m max C m over N waypoints" turned into offline's wording: "R deg", "median A m, p90 B
// m, max C m", N.
struct OracleLine {
  std::string rotation, figures;
  int n = 0;
};
OracleLine localizeTraceOracle(const std::string& text) {
  OracleLine o;
  const std::size_t r = text.find("(oracle rotation ");
  if (r == std::string::npos) return o;
  const std::size_t r_end = text.find(')', r);
  o.rotation = text.substr(r + 17, r_end - r - 17);
  double median, p90, max;
  if (std::sscanf(text.c_str() + r_end + 1, " median %lf m p90 %lf m max %lf m over %d", &median,
                  &p90, &max, &o.n) != 4)
    return o;
  char b[128];
  std::snprintf(b, sizeof b, "median %.2f m, p90 %.2f m, max %.2f m", median, p90, max);
  o.figures = b;
  return o;
}

// Offline's "dead reckoning with the oracle rotation (R deg, ...)" figures in the same shape.
OracleLine offlineOracle(const std::string& text) {
  OracleLine o;
  const std::string label = "dead reckoning with the oracle rotation (";
  const std::size_t r = text.find(label);
  if (r == std::string::npos) return o;
  o.rotation = text.substr(r + label.size(), text.find(',', r) - r - label.size());
  o.figures = figuresAfter(text, label);
  std::sscanf(text.c_str() + text.find("errors at "), "errors at %d", &o.n);
  return o;
}

// Waypoints on the run's own track, offset by a constant (0.6, -0.8) (1 m): every error is
// 1.00 m and the oracle's dead reckoning, started at the first, meets them all (rotation 0).
// Turned by 30 degrees about the start instead: each error is the chord of its turn, the oracle
// turns by 30.0 degrees. pdr_localize_trace on the run's steps.csv and waypoints.csv prints the
// same oracle figures.
TEST(OfflineScoring, WaypointsOnTheTrackOffsetOrTurnedGiveThatError) {
  const std::string tmp = ::testing::TempDir();
  const std::string csv = writeWalkCsv(tmp + "scoring_walk.csv", 100.0);
  const std::string plain = tmp + "scoring_plain", dir = tmp + "scoring_offset";
  ToolRun r = offline("--input " + csv + " --out " + plain + " --no-bag");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(fs::exists(plain + "/waypoints.csv"));  // a CSV of its own has no waypoints
  EXPECT_FALSE(fs::exists(plain + "/errors.csv"));
  const auto poses = table(plain + "/poses.csv");
  ASSERT_GE(poses.size(), 25u);
  // The first waypoint at the start (the first sample), then between steps.
  std::vector<double> times{poses[0][0]};
  for (std::size_t k = 3; k + 1 < poses.size(); k += 4)
    times.push_back(0.5 * (poses[k][0] + poses[k + 1][0]));
  const Eigen::Vector2d offset(0.6, -0.8);
  std::vector<Point> shifted;
  for (double t : times) {
    const Eigen::Vector2d p = poseAt(poses, t) + offset;
    shifted.push_back({t, p.x(), p.y()});
  }
  const std::string w = tmp + "scoring_offset.csv";
  writeWaypoints(w, shifted);
  r = offline("--input " + csv + " --out " + dir + " --no-bag --waypoints " + w);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(table(dir + "/poses.csv"), poses);  // scoring changes nothing of the run
  const auto written = table(dir + "/waypoints.csv");
  ASSERT_EQ(written.size(), shifted.size());
  for (std::size_t k = 0; k < written.size(); ++k) {
    EXPECT_NEAR(written[k][0], shifted[k].t, 1e-9);
    EXPECT_NEAR(written[k][1], shifted[k].x, 1e-9);
  }
  EXPECT_EQ(lines(dir + "/errors.csv")[0], "t,x,y,scored,estimate_x,estimate_y,error,oracle_error");
  const auto errors = table(dir + "/errors.csv");
  ASSERT_EQ(errors.size(), shifted.size() - 1);  // the first is the start
  for (const auto& e : errors) {
    EXPECT_EQ(e[3], 1.0);
    EXPECT_NEAR(e[6], 1.0, 1e-9) << "t = " << e[0];
    EXPECT_NEAR(e[7], 0.0, 1e-9) << "t = " << e[0];
  }
  const std::string n = std::to_string(errors.size());
  EXPECT_NE(r.out.find("errors at " + n +
                       " waypoints: dead reckoning median 1.00 m, p90 1.00 m, max 1.00 m; "
                       "dead reckoning with the oracle rotation (0.0 deg, fitted to the "
                       "waypoints) median 0.00 m, p90 0.00 m, max 0.00 m"),
            std::string::npos)
      << r.out;
  // ./pdr score-runs on the run's folder (its errors.csv): the run's own figures.
  const ToolRun pooled = runTool(PDR_SCORE_RUNS_EXE, dir);
  ASSERT_EQ(pooled.status, 0) << pooled.out;
  EXPECT_NE(pooled.out.find("estimate (poses.csv): 1 walk, " + n +
                            " points: median 1.00 m, p90 1.00 m, max 1.00 m;"),
            std::string::npos)
      << pooled.out;
  EXPECT_NE(pooled.out.find("oracle dead reckoning: 1 walk, " + n +
                            " points: median 0.00 m, p90 0.00 m, max 0.00 m;"),
            std::string::npos)
      << pooled.out;

  // Turned by 30 degrees about the start and moved to (40, 12).
  const double a = 30.0 * M_PI / 180.0;
  const Eigen::Vector2d p0(poses[0][1], poses[0][2]), c(40.0, 12.0);
  std::vector<Point> turned;
  std::vector<double> chords;
  for (double t : times) {
    const Eigen::Vector2d d = poseAt(poses, t) - p0;
    turned.push_back({t, c.x() + std::cos(a) * d.x() - std::sin(a) * d.y(),
                      c.y() + std::sin(a) * d.x() + std::cos(a) * d.y()});
    chords.push_back(
        std::hypot(turned.back().x - poseAt(poses, t).x(), turned.back().y - poseAt(poses, t).y()));
  }
  writeWaypoints(w, turned);
  r = offline("--input " + csv + " --out " + dir + " --no-bag --waypoints " + w);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto turned_errors = table(dir + "/errors.csv");
  ASSERT_EQ(turned_errors.size(), turned.size() - 1);
  for (std::size_t k = 0; k < turned_errors.size(); ++k) {
    EXPECT_NEAR(turned_errors[k][6], chords[k + 1], 1e-9) << k;
    EXPECT_NEAR(turned_errors[k][7], 0.0, 1e-9) << k;
  }
  const OracleLine ours = offlineOracle(r.out);
  EXPECT_EQ(ours.rotation, "30.0 deg") << r.out;
  const ToolRun pooled_turned = runTool(PDR_SCORE_RUNS_EXE, dir);
  EXPECT_NE(pooled_turned.out.find("estimate (poses.csv): 1 walk, " + n + " points: " +
                                   figuresAfter(r.out, "waypoints: dead reckoning") + ";"),
            std::string::npos)
      << pooled_turned.out << r.out;
  EXPECT_NE(pooled_turned.out.find("oracle dead reckoning: 1 walk, " + n +
                                   " points: " + ours.figures + ";"),
            std::string::npos)
      << pooled_turned.out << r.out;
  const ToolRun trace =
      runTool(PDR_LOCALIZE_TRACE_EXE,
              "--steps " + dir + "/steps.csv --waypoints " + dir + "/waypoints.csv");
  ASSERT_EQ(trace.status, 0) << trace.out;
  const OracleLine theirs = localizeTraceOracle(trace.out);
  EXPECT_EQ(theirs.rotation, ours.rotation) << trace.out << r.out;
  EXPECT_EQ(theirs.figures, ours.figures) << trace.out << r.out;
  EXPECT_EQ(theirs.n, ours.n);
  // The waypoints in the plot: the image differs from the run's without them.
  std::ifstream a_png(plain + "/trajectory.png", std::ios::binary),
      b_png(dir + "/trajectory.png", std::ios::binary);
  const std::string a_bytes((std::istreambuf_iterator<char>(a_png)), {}),
      b_bytes((std::istreambuf_iterator<char>(b_png)), {});
  EXPECT_FALSE(a_bytes.empty());
  EXPECT_NE(a_bytes, b_bytes);
}

// A waypoint file's bad row names the file, the line and the column; waypoints on another clock
// (none after the first within 1 s of the recording's span) are an error after the run; a
// waypoint within 1 s after the recording's end is scored with the track held at its end, one
// further after counted and not scored, by pdr_offline and pdr_localize_trace alike; the file
// may not be an output.
TEST(OfflineScoring, BadWaypointFilesAndWaypointsOutsideTheRecording) {
  const std::string tmp = ::testing::TempDir();
  const std::string csv = writeWalkCsv(tmp + "scoring_walk2.csv", 100.0);
  const std::string dir = tmp + "scoring_bad", w = tmp + "scoring_bad.csv";
  std::ofstream(w) << "t,x,y\n100,0,0\n105,abc,1\n";
  ToolRun r = offline("--input " + csv + " --out " + dir + " --no-bag --waypoints " + w);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(w + ": line 3, column 'x': 'abc' is not a finite number"), std::string::npos)
      << r.out;
  std::ofstream(w) << "t,x,y\n100,0,0\n99,1,1\n";
  r = offline("--input " + csv + " --out " + dir + " --no-bag --waypoints " + w);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(w + ": line 3: t goes backwards"), std::string::npos) << r.out;
  // On the walk's clock without its 100 s: none in the span.
  std::ofstream(w) << "t,x,y\n0,0,0\n5,1,1\n10,2,2\n";
  r = offline("--input " + csv + " --out " + dir + " --no-bag --waypoints " + w);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("2 waypoints more than 1 s outside the recording's time span [100.000, "
                       "124.990] s not scored (2 before it, 0 after it): t = 5.000 t = 10.000\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("--waypoints " + w +
                       ": no waypoint after the first lies within 1 s of the recording's time "
                       "span"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("the first waypoint (the start) is 100.000 s before the first sample"),
            std::string::npos)
      << r.out;
  // 0.51 s after the last sample (124.99 s): scored, with the track held at its end; 1.51 s
  // after: counted, its row scored 0 with no error.
  std::ofstream(w) << "t,x,y\n100,0,0\n110,1,1\n125.5,2,2\n126.5,3,3\n";
  r = offline("--input " + csv + " --out " + dir + " --no-bag --waypoints " + w);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("1 waypoint more than 1 s outside the recording's time span [100.000, "
                       "124.990] s not scored (0 before it, 1 after it): t = 126.500; 1 within "
                       "1 s outside it scored with the track held at its ends\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("errors at 2 waypoints: "), std::string::npos) << r.out;
  const auto errors = table(dir + "/errors.csv");
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0][3], 1.0);
  EXPECT_EQ(errors[1][3], 1.0);
  EXPECT_EQ(errors[2][3], 0.0);
  EXPECT_TRUE(std::isnan(errors[2][6]));
  EXPECT_TRUE(std::isfinite(errors[1][7]));  // the oracle's too
  const auto poses = table(dir + "/poses.csv");
  EXPECT_NEAR(errors[0][6], (poseAt(poses, 110.0) - Eigen::Vector2d(1, 1)).norm(), 1e-9);
  // The track's end: poses.csv's last row (its last step).
  const Eigen::Vector2d end(poses.back()[1], poses.back()[2]);
  EXPECT_NEAR(errors[1][4], end.x(), 1e-9);
  EXPECT_NEAR(errors[1][6], (end - Eigen::Vector2d(2, 2)).norm(), 1e-9);
  // pdr_localize_trace takes the same rule: told the recording's span (--span), or reading it
  // from a dataset's <id>.imu.csv, it scores the same 2 and prints the same oracle figures.
  const OracleLine ours = offlineOracle(r.out);
  ASSERT_EQ(ours.n, 2) << r.out;
  ToolRun trace = runTool(PDR_LOCALIZE_TRACE_EXE,
                          "--steps " + dir + "/steps.csv --waypoints " + w + " --span 100,124.99");
  ASSERT_EQ(trace.status, 0) << trace.out;
  EXPECT_NE(trace.out.find(w + ": 1 waypoint more than 1 s outside the recording's time span "
                               "[100.000, 124.990] s not scored (0 before it, 1 after it): t = "
                               "126.500; 1 within 1 s outside it scored with the track held at "
                               "its ends (the span from --span)"),
            std::string::npos)
      << trace.out;
  OracleLine theirs = localizeTraceOracle(trace.out);
  EXPECT_EQ(theirs.n, 2) << trace.out;
  EXPECT_EQ(theirs.rotation, ours.rotation) << trace.out << r.out;
  EXPECT_EQ(theirs.figures, ours.figures) << trace.out << r.out;
  EXPECT_NE(trace.out.find("(1 more than 1 s outside their recording's span not scored, 1 within "
                           "it held at its end)"),
            std::string::npos)
      << trace.out;
  const std::string set = tmp + "scoring_set";
  fs::create_directories(set + "/traces");
  fs::create_directories(set + "/steps");
  fs::copy_file(csv, set + "/traces/walk.imu.csv", fs::copy_options::overwrite_existing);
  fs::copy_file(w, set + "/traces/walk.waypoints.csv", fs::copy_options::overwrite_existing);
  fs::copy_file(dir + "/steps.csv", set + "/steps/walk.steps.csv",
                fs::copy_options::overwrite_existing);
  trace = runTool(PDR_LOCALIZE_TRACE_EXE, "--dataset " + set + " --steps-dir " + set + "/steps");
  ASSERT_EQ(trace.status, 0) << trace.out;
  EXPECT_NE(trace.out.find("not scored (0 before it, 1 after it): t = 126.500; 1 within 1 s "
                           "outside it scored with the track held at its ends (the span from " +
                           set + "/traces/walk.imu.csv)"),
            std::string::npos)
      << trace.out;
  theirs = localizeTraceOracle(trace.out);
  EXPECT_EQ(theirs.n, 2) << trace.out;
  EXPECT_EQ(theirs.figures, ours.figures) << trace.out << r.out;
  // With neither (the steps alone say nothing of when the recording ended) every later
  // waypoint is scored, the track held after its last step: the third one too.
  trace = runTool(PDR_LOCALIZE_TRACE_EXE, "--steps " + dir + "/steps.csv --waypoints " + w);
  ASSERT_EQ(trace.status, 0) << trace.out;
  EXPECT_EQ(trace.out.find("more than 1 s outside the recording's time span"), std::string::npos)
      << trace.out;
  EXPECT_NE(trace.out.find("(0 more than 1 s outside their recording's span not scored"),
            std::string::npos)
      << trace.out;
  EXPECT_EQ(localizeTraceOracle(trace.out).n, 3) << trace.out;
  // --span with --dataset, or backwards: bad arguments.
  EXPECT_EQ(runTool(PDR_LOCALIZE_TRACE_EXE,
                    "--dataset " + set + " --steps-dir " + set + "/steps --span 1,2")
                .status,
            2);
  EXPECT_EQ(runTool(PDR_LOCALIZE_TRACE_EXE,
                    "--steps " + dir + "/steps.csv --waypoints " + w + " --span 2,1")
                .status,
            2);
  // The earlier run's waypoints.csv given as the input of a run into the same folder.
  r = offline("--input " + csv + " --out " + dir + " --waypoints " + dir + "/waypoints.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("would overwrite the input"), std::string::npos) << r.out;
  // A later run without waypoints removes the earlier run's, saying so.
  r = offline("--input " + csv + " --out " + dir + " --no-bag");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("removed " + dir + "/errors.csv of an earlier run"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir + "/waypoints.csv"));
  // Arguments.
  EXPECT_EQ(
      offline("--input " + csv + " --out " + dir + " --waypoints " + w + " --no-waypoints").status,
      2);
}

// An Indoor Location trace holding the walk and five TYPE_WAYPOINT lines (one 2 s after its
// last sample) is scored at them without --waypoints; imported to a bag with --waypoints-out,
// the bag with that file gives the same errors.csv. --no-waypoints leaves them out.
TEST(OfflineScoring, AnIndoorLocationTraceIsScoredAtItsOwnWaypoints) {
  const std::string tmp = ::testing::TempDir();
  const std::string txt = tmp + "scoring_trace.txt";
  const long long t0 = 1574572522000LL;
  const auto samples = turningWalk();
  const std::vector<Point> waypoints = {{0.0, 10.0, 20.0},
                                        {6.0, 13.0, 20.5},
                                        {12.0, 16.0, 22.0},
                                        {20.0, 17.0, 27.0},
                                        {samples.back().t + 2.0, 17.0, 28.0}};
  {
    std::ofstream t(txt);
    t.precision(12);
    t << "#\tstartTime:1574572522000\n#\tSiteName:test\tFloorName:F1\n";
    std::size_t next = 0;
    for (const auto& x : samples) {
      const long long ms = t0 + std::llround(x.t * 1000.0);
      while (next < waypoints.size() && t0 + std::llround(waypoints[next].t * 1000.0) <= ms) {
        t << ms << "\tTYPE_WAYPOINT\t" << waypoints[next].x << '\t' << waypoints[next].y << '\n';
        ++next;
      }
      t << ms << "\tTYPE_ACCELEROMETER\t" << x.accel.x() << '\t' << x.accel.y() << '\t'
        << x.accel.z() << "\t3\n"
        << ms << "\tTYPE_GYROSCOPE\t" << x.gyro->x() << '\t' << x.gyro->y() << '\t' << x.gyro->z()
        << "\t3\n";
    }
    for (; next < waypoints.size(); ++next)
      t << t0 + std::llround(waypoints[next].t * 1000.0) << "\tTYPE_WAYPOINT\t" << waypoints[next].x
        << '\t' << waypoints[next].y << '\n';
  }
  const std::string dir = tmp + "scoring_trace";
  const std::string start = " --initial-pose 10,20,0 --no-bag";
  ToolRun r = offline("--input " + txt + " --format indoor-location --out " + dir + start);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("5 waypoints from " + txt + "'s TYPE_WAYPOINT lines"), std::string::npos)
      << r.out;
  const auto written = table(dir + "/waypoints.csv");
  ASSERT_EQ(written.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_NEAR(written[k][0], t0 / 1000.0 + waypoints[k].t, 1e-3) << k;  // Unix s, as steps.csv
    EXPECT_EQ(written[k][1], waypoints[k].x);
    EXPECT_EQ(written[k][2], waypoints[k].y);
  }
  const auto poses = table(dir + "/poses.csv");
  const auto errors = table(dir + "/errors.csv");
  ASSERT_EQ(errors.size(), 4u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(errors[k][3], 1.0);
    EXPECT_NEAR(
        errors[k][6],
        (poseAt(poses, written[k + 1][0]) - Eigen::Vector2d(written[k + 1][1], written[k + 1][2]))
            .norm(),
        1e-6)
        << k;
  }
  EXPECT_EQ(errors[3][3], 0.0);  // after the last sample
  EXPECT_NE(r.out.find("1 waypoint more than 1 s outside the recording's time span"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("errors at 3 waypoints: dead reckoning median "), std::string::npos)
      << r.out;

  // Through ./pdr import: the bag and import's waypoints give the same scores.
  const std::string bag = tmp + "scoring_trace.bag", w = tmp + "scoring_trace_waypoints.csv";
  const ToolRun imp = runTool(
      PDR_IMPORT_EXE, "--format indoor-location --waypoints-out " + w + " " + txt + " " + bag);
  ASSERT_EQ(imp.status, 0) << imp.out;
  const std::string via_bag = tmp + "scoring_trace_bag";
  r = offline("--input " + bag + " --out " + via_bag + start + " --waypoints " + w);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto bag_errors = table(via_bag + "/errors.csv");
  ASSERT_EQ(bag_errors.size(), errors.size());
  for (std::size_t k = 0; k < errors.size(); ++k)
    for (std::size_t j = 0; j < errors[k].size(); ++j) {
      if (std::isnan(errors[k][j])) {
        EXPECT_TRUE(std::isnan(bag_errors[k][j]));
      } else {
        EXPECT_NEAR(bag_errors[k][j], errors[k][j], 1e-6) << k << ", " << j;
      }
    }
  // The bag without the file: nothing to score.
  r = offline("--input " + bag + " --out " + via_bag + start);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(fs::exists(via_bag + "/errors.csv"));
  r = offline("--input " + txt + " --format indoor-location --out " + dir + start +
              " --no-waypoints");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/waypoints.csv"));

  // --start-at-waypoint: the trace's first TYPE_WAYPOINT (10, 20), read in a first pass, is
  // --initial-pose 10,20: the same run. The bag's --waypoints file's first, the same; the bag
  // without one: exit 1, named.
  const std::string given = tmp + "scoring_trace_given", at = tmp + "scoring_trace_at";
  r = offline("--input " + txt + " --format indoor-location --no-bag --out " + given +
              " --initial-pose 10,20");
  ASSERT_EQ(r.status, 0) << r.out;
  r = offline("--input " + txt + " --format indoor-location --no-bag --out " + at +
              " --start-at-waypoint");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("--start-at-waypoint: 10.000,20.000 (t = "), std::string::npos) << r.out;
  EXPECT_EQ(table(at + "/poses.csv"), table(given + "/poses.csv"));
  EXPECT_EQ(table(at + "/steps.csv"), table(given + "/steps.csv"));
  r = offline("--input " + bag + " --no-bag --out " + at + " --start-at-waypoint --waypoints " + w);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("--start-at-waypoint: 10.000,20.000 (t = "), std::string::npos) << r.out;
  r = offline("--input " + bag + " --no-bag --out " + at + " --start-at-waypoint");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("--start-at-waypoint: " + bag + " has no surveyed points"),
            std::string::npos)
      << r.out;
}

// A GetSensorData logfile's POSI lines are its waypoints, east/north of the first [m], the
// positions ./pdr import --waypoints-out writes (less import's 1 s offset: offline keeps the
// app's clock). The app's placeholder (latitude 0, longitude 0) is an error naming
// --no-waypoints, which runs the logfile without them.
TEST(OfflineScoring, AGetSensorDataLogfileIsScoredAtItsPositions) {
  const std::string tmp = ::testing::TempDir();
  const std::string log = tmp + "scoring_logfile.txt";
  const auto samples = turningWalk();
  auto write = [&](bool placeholder) {
    std::ofstream l(log);
    l << "% LogFile created by the 'GetSensorData' App for Android.\n";
    char b[256];
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const auto& x = samples[k];
      std::snprintf(b, sizeof b,
                    "ACCE;%.3f;%.3f;%.9f;%.9f;%.9f;3\nGYRO;%.3f;%.3f;%.9f;%.9f;%.9f;3\n", x.t,
                    x.t + 500.0, x.accel.x(), x.accel.y(), x.accel.z(), x.t, x.t + 500.0,
                    x.gyro->x(), x.gyro->y(), x.gyro->z());
      l << b;
      if (k % 500 == 0) {
        const double lat = placeholder && k == 1000 ? 0.0 : 40.3 + 1e-5 * k;
        const double lon = placeholder && k == 1000 ? 0.0 : -3.7 + 2e-5 * k;
        std::snprintf(b, sizeof b, "POSI;%.3f;%zu;%.8f;%.8f;0;0\n", x.t, k / 500, lat, lon);
        l << b;
      }
    }
  };
  write(false);
  const std::string dir = tmp + "scoring_logfile", w = tmp + "scoring_logfile_waypoints.csv";
  ToolRun r = offline("--input " + log + " --out " + dir + " --no-bag");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("'s POSI lines (east, north of the first)"), std::string::npos) << r.out;
  const ToolRun imp = runTool(
      PDR_IMPORT_EXE, "--waypoints-out " + w + " " + log + " " + tmp + "scoring_logfile.bag");
  ASSERT_EQ(imp.status, 0) << imp.out;
  const auto ours = table(dir + "/waypoints.csv"), theirs = table(w);
  ASSERT_EQ(ours.size(), theirs.size());
  ASSERT_GE(ours.size(), 4u);
  for (std::size_t k = 0; k < ours.size(); ++k) {
    EXPECT_NEAR(ours[k][0], theirs[k][0] - 1.0, 1e-9) << k;
    EXPECT_NEAR(ours[k][1], theirs[k][1], 1e-6) << k;
    EXPECT_NEAR(ours[k][2], theirs[k][2], 1e-6) << k;
  }
  EXPECT_GT(ours.back()[1], 10.0);  // east: 2e-5 deg a sample
  const auto errors = table(dir + "/errors.csv");
  EXPECT_EQ(errors.size(), ours.size() - 1);
  // With import's clock (--time-offset 1) the waypoints move with the samples: import's file
  // exactly, and the same errors (columns 3-7: scored, the estimate, its error, the oracle's).
  r = offline("--input " + log + " --out " + dir + "_shifted --no-bag --time-offset 1");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto shifted = table(dir + "_shifted/waypoints.csv");
  ASSERT_EQ(shifted.size(), theirs.size());
  for (std::size_t k = 0; k < shifted.size(); ++k) EXPECT_NEAR(shifted[k][0], theirs[k][0], 1e-9);
  const auto shifted_errors = table(dir + "_shifted/errors.csv");
  ASSERT_EQ(shifted_errors.size(), errors.size());
  for (std::size_t k = 0; k < errors.size(); ++k)
    for (std::size_t c = 3; c < 8; ++c)
      EXPECT_NEAR(shifted_errors[k][c], errors[k][c], 1e-4) << "row " << k << " column " << c;
  write(true);
  r = offline("--input " + log + " --out " + dir + " --no-bag");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("POSI at latitude 0, longitude 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--no-waypoints runs without them"), std::string::npos) << r.out;
  r = offline("--input " + log + " --out " + dir + " --no-bag --no-waypoints");
  EXPECT_EQ(r.status, 0) << r.out;
}

// An OxIOD sequence's Vicon track (viN.csv beside imuN.csv) is its waypoints, one a second, as
// ./pdr import --waypoints-out writes them (less its 1 s offset); without the file, a note.
TEST(OfflineScoring, AnOxiodSequenceIsScoredAtItsViconTrack) {
  const std::string tmp = ::testing::TempDir() + "scoring_oxiod/";
  fs::create_directories(tmp);
  const auto samples = turningWalk();
  {
    std::ofstream imu(tmp + "imu3.csv"), vi(tmp + "vi3.csv");
    char b[512];
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const auto& x = samples[k];
      const Eigen::Vector3d gravity = -x.accel / 9.81;  // CoreMotion's, in g (user part 0)
      std::snprintf(b, sizeof b,
                    "1.4955e+11,0,0,0,%.12e,%.12e,%.12e,%.12e,%.12e,%.12e,0,0,0,20,0,-40\n",
                    x.gyro->x(), x.gyro->y(), x.gyro->z(), gravity.x(), gravity.y(), gravity.z());
      imu << b;
      std::snprintf(b, sizeof b, "1.4955e+11,%zu,%.6f,%.6f,1.2,0,0,0,1\n", 1000 + k, 0.01 * k,
                    -0.005 * k);
      vi << b;
    }
  }
  const std::string dir = tmp + "out", w = tmp + "w.csv";
  ToolRun r = offline("--input " + tmp + "imu3.csv --format oxiod --out " + dir + " --no-bag");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("vi3.csv's Vicon track (one a second)"), std::string::npos) << r.out;
  const ToolRun imp = runTool(
      PDR_IMPORT_EXE, "--format oxiod " + tmp + "imu3.csv " + tmp + "seq.bag --waypoints-out " + w);
  ASSERT_EQ(imp.status, 0) << imp.out;
  const auto ours = table(dir + "/waypoints.csv"), theirs = table(w);
  ASSERT_EQ(ours.size(), theirs.size());
  EXPECT_EQ(ours.size(), static_cast<std::size_t>(std::ceil(samples.size() / 100.0)));
  for (std::size_t k = 0; k < ours.size(); ++k) {
    EXPECT_NEAR(ours[k][0], theirs[k][0] - 1.0, 1e-9) << k;
    EXPECT_NEAR(ours[k][0], static_cast<double>(k), 1e-9) << k;  // row 100 k at 100 Hz
    EXPECT_NEAR(ours[k][1], theirs[k][1], 1e-12) << k;
  }
  fs::remove(tmp + "vi3.csv");
  r = offline("--input " + tmp + "imu3.csv --format oxiod --out " + dir + " --no-bag");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("no Vicon file " + tmp + "vi3.csv beside it"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/waypoints.csv"));
  fs::remove_all(tmp);
}

// A site-1 trace as the dataset holds it (<id>.imu.csv, <id>.waypoints.csv beside it), with the
// root README's handheld command: offline scores it at its waypoints without --waypoints, prints
// the figures, and pdr_localize_trace on the run's steps.csv and waypoints.csv prints the same
// oracle dead reckoning; the errors are the test's own interpolation of poses.csv and
// smoothed.csv at the waypoints' times.
TEST(OfflineScoring, Site1TraceWithItsWaypoints) {
  // The datasets folder: $PDR_DATASETS_DIR when set (scripts/check_dataset_split.sh's stand-in
  // split), else the one fixed at compile time.
  const char* env = std::getenv("PDR_DATASETS_DIR");
  const std::string site =
      std::string(env && *env ? env : PDR_DATASETS_DIR) + "/indoor-location-site1-f1";
  // The first trace of the folder (sorted ids) with its waypoints beside it: on the dataset as
  // shipped 5dd9e7aac5b77e0006b1732b, the root README's example.
  std::vector<std::string> ids;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(site + "/traces", ec)) {
    const std::string name = e.path().filename().string();
    const std::size_t suffix = name.rfind(".imu.csv");
    if (suffix != std::string::npos && suffix + 8 == name.size() &&
        fs::exists(site + "/traces/" + name.substr(0, suffix) + ".waypoints.csv"))
      ids.push_back(name.substr(0, suffix));
  }
  if (ids.empty() || !fs::exists(site + "/map.yaml")) {
    std::printf(
        "[ SKIP ] offline scoring on site 1: no <id>.imu.csv with its waypoints in %s/traces, or "
        "no map.yaml\n",
        site.c_str());
    GTEST_SKIP() << site << " is absent: site-1 scoring not run";
  }
  std::sort(ids.begin(), ids.end());
  const std::string id = ids.front();
  const std::string imu = site + "/traces/" + id + ".imu.csv";
  const auto wps = table(site + "/traces/" + id + ".waypoints.csv");
  ASSERT_GE(wps.size(), 2u);
  char start[64];
  std::snprintf(start, sizeof start, "%.6f,%.6f", wps[0][1], wps[0][2]);
  const std::string dir = ::testing::TempDir() + "scoring_site1";
  const ToolRun r =
      offline("--input " + imu + " --out " + dir + " --placement handheld --map " + site +
              "/map.yaml --flatten-alpha --initial-pose " + start +
              " --magnetometer --mag-initial-yaw --mag-gain 0 --heading-prior 0.05,0.3 "
              "--mag-observation 1.62,0.5 --smooth --no-bag");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(id + ".waypoints.csv (beside " + imu + ")"), std::string::npos) << r.out;
  const std::size_t line = r.out.find("errors at ");
  ASSERT_NE(line, std::string::npos) << r.out;
  std::printf("[ FIGURE ] offline scoring, site-1 %s: %s\n", id.c_str(),
              r.out.substr(line, r.out.find('\n', line) - line).c_str());
  const auto errors = table(dir + "/errors.csv");
  const auto poses = table(dir + "/poses.csv"), smoothed = table(dir + "/smoothed.csv");
  ASSERT_EQ(errors.size(), wps.size() - 1);
  // poses.csv's and smoothed.csv's stamps are written to 12 significant digits, 10 ms on Unix
  // time: the test's interpolation of them is within 10 ms of walking (< 2.5 cm) of the run's.
  for (std::size_t k = 0; k < errors.size(); ++k) {
    if (errors[k][3] == 0.0) continue;  // not scored: more than 1 s outside the recording
    const Eigen::Vector2d w(errors[k][1], errors[k][2]);
    const Eigen::Vector2d e(errors[k][4], errors[k][5]), m(errors[k][8], errors[k][9]);
    EXPECT_NEAR(errors[k][6], (e - w).norm(), 1e-9) << k;
    EXPECT_NEAR(errors[k][10], (m - w).norm(), 1e-9) << k;
    EXPECT_LT((poseAt(poses, errors[k][0]) - e).norm(), 0.025) << k;
    EXPECT_LT((poseAt(smoothed, errors[k][0]) - m).norm(), 0.025) << k;
  }
  // pdr_localize_trace given the same waypoints and the recording's span (its first and last
  // sample) scores the same ones by the same rule.
  const auto samples = table(imu);
  char span[96];
  std::snprintf(span, sizeof span, "%.17g,%.17g", samples.front()[0], samples.back()[0]);
  const ToolRun trace =
      runTool(PDR_LOCALIZE_TRACE_EXE,
              "--steps " + dir + "/steps.csv --waypoints " + dir + "/waypoints.csv --span " + span);
  ASSERT_EQ(trace.status, 0) << trace.out;
  const OracleLine ours = offlineOracle(r.out), theirs = localizeTraceOracle(trace.out);
  std::printf("[ FIGURE ] pdr_localize_trace on that run's steps.csv: %s",
              trace.out
                  .substr(trace.out.find("dead reckoning"),
                          trace.out.find('\n') + 1 - trace.out.find("dead reckoning"))
                  .c_str());
  EXPECT_FALSE(ours.figures.empty()) << r.out;
  EXPECT_EQ(theirs.rotation, ours.rotation) << trace.out << r.out;
  EXPECT_EQ(theirs.figures, ours.figures) << trace.out << r.out;
  EXPECT_EQ(theirs.n, ours.n);
}

}  // namespace
