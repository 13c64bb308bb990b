// ./pdr report on result bags written here with known content: the summary's figures, the bag
// reader's angles and namespaces, the figures written, and the errors for bad input.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <pdr_msgs/Step.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Float64.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "pdr_driver/ros/testing/damaged_bag.h"
#include "pdr_launch/report.h"
#include "pdr_launch/ros/report_bag_reader.h"
#include "pdr_localization/io/map_io.h"

namespace fs = std::filesystem;

namespace {

constexpr double kRoll = 5.0 * M_PI / 180.0, kPitch = -3.0 * M_PI / 180.0;
constexpr int kSteps = 12;

struct ToolRun {
  int status;
  std::string output;
};

ToolRun runExe(const std::string& exe, const std::string& args) {
  ToolRun r{-1, ""};
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen((exe + " " + args + " 2>&1").c_str(), "r"), pclose);
  char buf[512];
  while (fgets(buf, sizeof buf, p.get())) r.output += buf;
  const int raw = pclose(p.release());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

ToolRun runTool(const std::string& args) { return runExe(PDR_REPORT_EXE, args); }

fs::path tmpDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("pdr_report_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Steps every 0.5 s from t0 + 1 s, lengths 0.60, 0.61, ..., heading turning to 90 degrees.
void writeWalk(rosbag::Bag& bag, const std::string& ns, bool with_imu) {
  const double t0 = 100.0;
  if (with_imu) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(kPitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(kRoll, Eigen::Vector3d::UnitX()));
    for (int i = 0; i < 800; ++i) {
      sensor_msgs::Imu m;
      m.header.stamp = ros::Time(t0 + 0.01 * i);
      m.orientation.w = q.w();
      m.orientation.x = q.x();
      m.orientation.y = q.y();
      m.orientation.z = q.z();
      bag.write(ns + "/imu/data", m.header.stamp, m);
      std_msgs::Float64 v;
      v.data = std::sin(2.0 * M_PI * 2.0 * 0.01 * i);
      bag.write(ns + "/pdr/forward_velocity", m.header.stamp, v);
    }
  }
  Eigen::Vector2d p(1.0, 1.0);
  for (int i = 0; i < kSteps; ++i) {
    pdr_msgs::Step s;
    s.event.header.stamp = ros::Time(t0 + 1.0 + 0.5 * i);
    s.event.frequency = 2.0;
    s.event.strength = 1.2;
    s.event.heading = 0.5 * M_PI * i / (kSteps - 1);
    s.event.heading_valid = true;
    s.length = 0.60 + 0.01 * i;
    bag.write(ns + "/pdr/steps", s.event.header.stamp, s);
    p += s.length * Eigen::Vector2d(std::cos(s.event.heading), std::sin(s.event.heading));
    geometry_msgs::PoseWithCovarianceStamped pose;
    pose.header.stamp = s.event.header.stamp;
    pose.pose.pose.position.x = p.x();
    pose.pose.pose.position.y = p.y();
    pose.pose.pose.orientation.z = std::sin(0.5 * s.event.heading);
    pose.pose.pose.orientation.w = std::cos(0.5 * s.event.heading);
    pose.pose.covariance[0] = pose.pose.covariance[7] = 0.01;
    bag.write(ns + "/pdr/pose", pose.header.stamp, pose);
  }
}

void writeMap(rosbag::Bag& bag) {
  nav_msgs::OccupancyGrid g;
  g.header.stamp = ros::Time(100.0);
  g.info.resolution = 0.1;
  g.info.width = 100;
  g.info.height = 100;
  g.info.origin.orientation.w = 1.0;
  g.data.assign(100 * 100, 0);
  for (int k = 0; k < 100; ++k) g.data[k] = g.data[k * 100] = 100;  // two walls
  bag.write("/map", g.header.stamp, g);
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

int countColour(const pdr_localization::RasterImage& im, int r, int g, int b) {
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (im.at(x, y, 0) == r && im.at(x, y, 1) == g && im.at(x, y, 2) == b) ++n;
  return n;
}

TEST(Report, ReaderRecoversWhatWasRecorded) {
  const fs::path dir = tmpDir("reader");
  const std::string path = (dir / "result.bag").string();
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    writeWalk(bag, "", true);
    writeMap(bag);
  }
  const pdr_launch::ReportData d = pdr_launch::readReportBag(path);
  ASSERT_EQ(d.attitude.size(), 800u);
  EXPECT_NEAR(d.attitude[10].roll, kRoll, 1e-9);
  EXPECT_NEAR(d.attitude[10].pitch, kPitch, 1e-9);
  ASSERT_EQ(d.steps.size(), static_cast<std::size_t>(kSteps));
  EXPECT_EQ(d.poses.size(), static_cast<std::size_t>(kSteps));
  EXPECT_EQ(d.forward_velocity.size(), 800u);
  ASSERT_TRUE(d.map.has_value());
  EXPECT_EQ(d.map->width(), 100);

  const pdr_launch::ReportSummary s = pdr_launch::summarize(d);
  double distance = 0.0;
  for (int i = 0; i < kSteps; ++i) distance += 0.60 + 0.01 * i;
  EXPECT_EQ(s.steps, static_cast<std::size_t>(kSteps));
  EXPECT_NEAR(s.distance, distance, 1e-12);
  EXPECT_NEAR(s.mean_length, distance / kSteps, 1e-12);
  // 12 steps 0.5 s apart: 11 intervals in 5.5 s = 120 steps per minute.
  EXPECT_NEAR(s.cadence, 120.0, 1e-9);
  EXPECT_NEAR(s.duration, 7.99, 1e-6);
}

TEST(Report, CadenceLeavesOutPauses) {
  // Two bouts of 11 steps 0.5 s apart (10 intervals each, 120 steps/min) with a 10 s stop
  // between them, then one step 1.9 s later (the slowest interval still counted).
  pdr_launch::ReportData d;
  double t = 0.0;
  for (int bout = 0; bout < 2; ++bout) {
    for (int k = 0; k < 11; ++k, t += 0.5) d.steps.push_back({t, 0.6, 2.0, 1.0, 0.0, true});
    t += 10.0;
  }
  d.steps.push_back({d.steps.back().t + 1.9, 0.6, 0.5, 1.0, 0.0, true});
  const pdr_launch::ReportSummary s = pdr_launch::summarize(d);
  // 21 intervals in 20 x 0.5 + 1.9 s; the 10.5 s gap is not walking.
  EXPECT_NEAR(s.cadence, 60.0 * 21 / (20 * 0.5 + 1.9), 1e-9);
}

TEST(Report, ToolWritesTheFiguresAndTheSummary) {
  const fs::path dir = tmpDir("tool");
  {
    rosbag::Bag bag((dir / "result.bag").string(), rosbag::bagmode::Write);
    writeWalk(bag, "", true);
    writeMap(bag);
  }
  // A folder with result.bag in it (the offline runner's layout) works like the bag itself.
  const ToolRun r = runTool(dir.string() + " --out " + (dir / "report").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("steps: 12, distance: 7.86 m"), std::string::npos) << r.output;
  const std::string md = slurp(dir / "report" / "report.md");
  EXPECT_NE(md.find("| steps | 12 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| distance (sum of step lengths) | 7.86 m |"), std::string::npos) << md;
  EXPECT_NE(md.find("120.0 steps/min"), std::string::npos) << md;
  EXPECT_EQ(md.find("Not shown"), std::string::npos) << md;
  for (const char* f : {"report_trajectory.png", "report_attitude.png", "report_steps.png",
                        "report_step_length.png", "report_heading.png"}) {
    EXPECT_NE(md.find(std::string("](") + f + ")"), std::string::npos) << f;
    EXPECT_TRUE(fs::exists(dir / "report" / f)) << f;
  }
  // Roll (red, +5 deg) is drawn above pitch (blue, -3 deg) in the attitude figure.
  const auto att = pdr_localization::io::readPng((dir / "report" / "report_attitude.png").string());
  long red_y = 0, blue_y = 0;
  int red = 0, blue = 0;
  for (int y = 0; y < att.height; ++y) {
    for (int x = 100; x < att.width - 30; ++x) {
      if (att.at(x, y, 0) == 220 && att.at(x, y, 1) == 20 && att.at(x, y, 2) == 60)
        red_y += y, ++red;
      if (att.at(x, y, 0) == 30 && att.at(x, y, 1) == 90 && att.at(x, y, 2) == 220)
        blue_y += y, ++blue;
    }
  }
  ASSERT_GT(red, 500);
  ASSERT_GT(blue, 500);
  EXPECT_LT(red_y / red, blue_y / blue);
  // The trajectory is drawn over the map: occupied (black) wall cells and the path colour.
  const auto traj =
      pdr_localization::io::readPng((dir / "report" / "report_trajectory.png").string());
  EXPECT_GT(countColour(traj, 220, 20, 60), 100);
  EXPECT_GT(countColour(traj, 0, 0, 0), 100);
  std::printf("[ FIGURE ] pdr_report on a 12-step bag: %s", r.output.c_str());
}

// A full disk: report.md is /dev/full, so its text is lost when it is flushed; the tool must
// fail naming it, not print a summary of a report that is not there.
TEST(Report, AFullDiskFailsNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  const fs::path dir = tmpDir("full");
  {
    rosbag::Bag bag((dir / "result.bag").string(), rosbag::bagmode::Write);
    writeWalk(bag, "", true);
  }
  fs::create_directories(dir / "report");
  fs::remove(dir / "report" / "report.md");
  fs::create_symlink("/dev/full", dir / "report" / "report.md");
  const ToolRun r = runTool(dir.string() + " --out " + (dir / "report").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "report" / "report.md").string() + ": write failed"),
            std::string::npos)
      << r.output;
  fs::remove(dir / "report" / "report.md");
}

TEST(Report, SaysWhatIsMissing) {
  const fs::path dir = tmpDir("missing");
  const std::string path = (dir / "steps_only.bag").string();
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    writeWalk(bag, "", false);
  }
  const ToolRun r = runTool(path + " --out " + (dir / "report").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string md = slurp(dir / "report" / "report.md");
  EXPECT_NE(md.find("report_attitude.png: no imu/data in the recording"), std::string::npos) << md;
  EXPECT_NE(md.find("no pdr/forward_velocity"), std::string::npos) << md;
  EXPECT_FALSE(fs::exists(dir / "report" / "report_attitude.png"));
  // A full report, then this one into the same folder: the attitude figure of the first (another
  // bag) is removed, said so, not left beside a report.md that does not link it.
  const std::string full = (dir / "full.bag").string();
  {
    rosbag::Bag bag(full, rosbag::bagmode::Write);
    writeWalk(bag, "", true);
  }
  ASSERT_EQ(runTool(full + " --out " + (dir / "again").string()).status, 0);
  ASSERT_TRUE(fs::exists(dir / "again" / "report_attitude.png"));
  const ToolRun again = runTool(path + " --out " + (dir / "again").string());
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_FALSE(fs::exists(dir / "again" / "report_attitude.png"));
  EXPECT_NE(again.output.find("removed " + (dir / "again").string() +
                              "/report_attitude.png of an earlier report (not drawn from this "
                              "bag)"),
            std::string::npos)
      << again.output;
  EXPECT_TRUE(fs::exists(dir / "again" / "report_steps.png"));  // drawn again, kept
}

TEST(Report, SeveralWalkersNeedANamespace) {
  const fs::path dir = tmpDir("walkers");
  const std::string path = (dir / "two.bag").string();
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    writeWalk(bag, "/alice", true);
    writeWalk(bag, "/bob", false);
  }
  ToolRun r = runTool(path + " --out " + (dir / "r").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(
      r.output.find(path + ": several walkers in the bag (/alice, /bob): choose one with --ns"),
      std::string::npos)
      << r.output;
  r = runTool(path + " --ns bob --out " + (dir / "bob").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("steps: 12"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "bob" / "report_attitude.png"));  // bob has no imu/data
  r = runTool(path + " --ns carol --out " + (dir / "c").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("no walker under the namespace 'carol'"), std::string::npos) << r.output;
}

TEST(Report, ReferenceErrorsByHand) {
  // Track: (0,0) at t=10, (2,0) at t=12, (2,2) at t=14. References: t=9 (before the track),
  // t=11 at (1,1) -> estimate (1,0), error 1; t=13 at (2,1) -> estimate (2,1), error 0;
  // t=20 at (5,6) -> the track holds (2,2): error 5.
  const std::vector<pdr_localization::TrackPoint> track{{10.0, 0, 0}, {12.0, 2, 0}, {14.0, 2, 2}};
  const std::vector<pdr_launch::ReferencePoint> ref{
      {9.0, {0, 0}}, {11.0, {1, 1}}, {13.0, {2, 1}}, {20.0, {5, 6}}};
  const pdr_launch::ReferenceComparison c = pdr_launch::compareWithReference(track, ref);
  EXPECT_EQ(c.before_track, 1u);
  EXPECT_EQ(c.after_track, 1u);
  ASSERT_EQ(c.errors.size(), 3u);
  EXPECT_NEAR(c.errors[0].estimate.x(), 1.0, 1e-12);
  EXPECT_NEAR(c.errors[0].error, 1.0, 1e-12);
  EXPECT_NEAR(c.errors[1].error, 0.0, 1e-12);
  EXPECT_NEAR(c.errors[2].error, 5.0, 1e-12);
  EXPECT_NEAR(c.median, 1.0, 1e-12);
  EXPECT_NEAR(c.p90, 1.0 + 0.8 * 4.0, 1e-12);  // linear between the 2nd and 3rd of 3
  EXPECT_NEAR(c.max, 5.0, 1e-12);
}

TEST(Report, ReferenceCsvLayoutsAndErrors) {
  const fs::path dir = tmpDir("reference_csv");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream((dir / name).string()) << text;
    return (dir / name).string();
  };
  // The simulator's truth layout: other columns, another order.
  auto pts = pdr_launch::readReferencePoints(
      write("truth.csv", "t,length,heading,x,y\n1.5,0.6,0,0.6,0\n\n2.0,0.6,0,1.2,0.25\n"));
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_DOUBLE_EQ(pts[1].t, 2.0);
  EXPECT_DOUBLE_EQ(pts[1].p.y(), 0.25);
  const auto errorOf = [&](const std::string& text) {
    const std::string path = write("bad.csv", text);
    try {
      pdr_launch::readReferencePoints(path);
    } catch (const std::runtime_error& e) {
      const std::string m = e.what();
      return m.substr(0, path.size()) == path ? m.substr(path.size()) : m;
    }
    return std::string("no error");
  };
  EXPECT_EQ(errorOf("t,x\n1,2\n"), ": line 1: missing column 'y'");
  EXPECT_EQ(errorOf("t,x,y\n1,2,abc\n"), ": line 2, column 'y': 'abc' is not a finite number");
  // The number syntax of the suite's other readers (pdr_driver/decimal_number.h): strtod's "1."
  // (what a file cut after the point leaves), hexadecimal and inf are not numbers of a CSV.
  EXPECT_EQ(errorOf("t,x,y\n1,1.,3\n"), ": line 2, column 'x': '1.' is not a finite number");
  EXPECT_EQ(errorOf("t,x,y\n0x10,2,3\n"), ": line 2, column 't': '0x10' is not a finite number");
  EXPECT_EQ(errorOf("t,x,y\n1,2,3\n2,inf,3\n"),
            ": line 3, column 'x': 'inf' is not a finite number");
  EXPECT_EQ(errorOf("t,x,y\n1,2,3\n2,2,3."),
            ": line 3, column 'y': '3.' is not a finite number (the last line, without a line "
            "end: is the file cut short?)");
  // A binary value is quoted with its bytes escaped, not put raw on the terminal.
  EXPECT_EQ(errorOf(std::string("t,x,y\n1,2,\x1f\x8b\x00\xff\n", 15)),
            ": line 2, column 'y': '\\x1f\\x8b\\x00\\xff' is not a finite number");
  EXPECT_EQ(errorOf("t,x,y\n1,2\n"), ": line 2: 2 values, the header has 3 columns");
  EXPECT_EQ(errorOf("t,x,y\n2,0,0\n1,0,0\n"), ": line 3: t goes backwards");
  EXPECT_EQ(errorOf("t,x,y\n"), ": no rows below the header");
  // A column named twice is refused (the first one was taken); a byte-order mark (a
  // spreadsheet's "CSV UTF-8") before the header is not part of the name t.
  EXPECT_EQ(errorOf("t,x,y,x\n1,2,3,4\n"), ": line 1: column 'x' appears twice");
  try {
    pdr_launch::readReferencePoints(dir.string());
    ADD_FAILURE() << "no error for a folder";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": is a folder, not a file");
  }
  pts = pdr_launch::readReferencePoints(write("bom.csv", "\xEF\xBB\xBFt,x,y\r\n1,2,3\r\n"));
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_DOUBLE_EQ(pts[0].t, 1.0);
  EXPECT_DOUBLE_EQ(pts[0].p.y(), 3.0);
}

TEST(Report, ToolComparesWithReferencePoints) {
  const fs::path dir = tmpDir("reference_tool");
  {
    rosbag::Bag bag((dir / "result.bag").string(), rosbag::bagmode::Write);
    writeWalk(bag, "", false);
  }
  // writeWalk's first pose: (1.6, 1.0) at t = 101. A reference there 0.3 m off, and one at
  // t = 90 (before the walk).
  std::ofstream((dir / "ref.csv").string()) << "t,x,y\n90,1,1\n101,1.6,1.3\n";
  const ToolRun r = runTool(dir.string() + " --out " + (dir / "report").string() + " --reference " +
                            (dir / "ref.csv").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("error at 1 reference points: median 0.30 m"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("(1 before the first estimate, not compared; 0 after the last)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("same time base"), std::string::npos) << r.output;
  // The same points a day later (another time base): all after the walk, said so.
  std::ofstream((dir / "late.csv").string()) << "t,x,y\n86500,1,1\n86501,1.6,1.3\n";
  const ToolRun late = runTool(dir.string() + " --out " + (dir / "late").string() +
                               " --reference " + (dir / "late.csv").string());
  ASSERT_EQ(late.status, 0) << late.output;
  EXPECT_NE(late.output.find("0 before the first estimate, not compared; 2 after the last"),
            std::string::npos)
      << late.output;
  EXPECT_NE(late.output.find("are the reference and the recording in the same time base?"),
            std::string::npos)
      << late.output;
  const std::string md = slurp(dir / "report" / "report.md");
  EXPECT_NE(md.find("| 101.000 | 1.60, 1.30 | 1.60, 1.00 | 0.30 |"), std::string::npos) << md;
  const auto traj =
      pdr_localization::io::readPng((dir / "report" / "report_trajectory.png").string());
  EXPECT_GT(countColour(traj, 230, 130, 0), 20);  // the reference marker
  const ToolRun bad = runTool(dir.string() + " --out " + (dir / "r2").string() + " --reference " +
                              (dir / "missing.csv").string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("missing.csv: cannot open"), std::string::npos) << bad.output;
}

TEST(Report, BadInput) {
  ToolRun r = runTool("/nonexistent/walk.bag --out /tmp/x");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("/nonexistent/walk.bag: cannot read the bag"), std::string::npos)
      << r.output;
  r = runTool("--out /tmp/x");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("an input and --out are required"), std::string::npos);
  const fs::path dir = tmpDir("empty");
  r = runTool(dir.string() + " --out /tmp/x");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("is a folder without result.bag"), std::string::npos) << r.output;
  // A run folder whose result.bag is itself a folder.
  fs::create_directories(dir / "result.bag");
  r = runTool(dir.string() + " --out /tmp/x");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find((dir / "result.bag").string() +
                          ": cannot read the bag: is a folder, not a bag file"),
            std::string::npos)
      << r.output;
}

// A damaged result bag: a step whose bytes no longer read as pdr_msgs/Step stopped the report
// with roscpp's bare "Buffer Overrun"; the error names the bag, the topic and where. A bag cut
// short (its index is at the end) is refused before the first message.
TEST(Report, ADamagedBagIsNamedWithTheTopicAndTheLastGoodMessage) {
  const fs::path dir = tmpDir("damaged");
  const std::string path = (dir / "result.bag").string();
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int i = 0; i < 5; ++i) {
      pdr_msgs::Step s;
      s.event.header.stamp = ros::Time(100.0 + i);
      s.event.header.frame_id = i == 3 ? pdr_driver::testing::kDamageMarker : "base_link";
      s.length = 0.7;
      bag.write("pdr/steps", s.event.header.stamp, s);
    }
  }
  const std::uintmax_t size = fs::file_size(path);
  pdr_driver::testing::damageMessageWithText(path);
  const std::string damaged = path +
                              ": the message on pdr/steps at 103.000000000 s does not read as its "
                              "type pdr_msgs/Step (Buffer Overrun): is the bag damaged? (the last "
                              "good message: pdr/steps at 102.000000000 s)";
  ToolRun r = runTool(path + " --out " + (dir / "report").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(damaged), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "report" / "report.md"));
  // pdr_demo_summary reads the same bag as its --result.
  r = runExe(PDR_DEMO_SUMMARY_EXE,
             "--result " + path + " --truth " + path + " --out " + (dir / "demo").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("--result " + damaged), std::string::npos) << r.output;
  fs::resize_file(path, size / 2);
  r = runTool(dir.string() + " --out " + (dir / "report").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(path + ": cannot read the bag (before the first message): "),
            std::string::npos)
      << r.output;
}

// ./pdr report RUN --out RUN (the report beside the run it reports): the files ./pdr offline
// writes there (trajectory.png with its waypoints, steps.csv, ...) and those of
// ./pdr demo-summary are not overwritten: the report's figures are named report_*.png.
TEST(Report, AReportInARunsFolderKeepsTheRunsFiles) {
  const fs::path dir = tmpDir("beside_the_run");
  {
    rosbag::Bag bag((dir / "result.bag").string(), rosbag::bagmode::Write);
    writeWalk(bag, "", true);
    writeMap(bag);
  }
  const char* const theirs[] = {"trajectory.png", "steps.csv",     "poses.csv",
                                "smoothed.csv",   "waypoints.csv", "errors.csv"};
  for (const char* f : theirs) std::ofstream((dir / f).string()) << "the run's own " << f;
  const ToolRun r = runTool(dir.string() + " --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : theirs) EXPECT_EQ(slurp(dir / f), std::string("the run's own ") + f) << f;
  for (const char* f : {"report.md", "report_trajectory.png", "report_attitude.png",
                        "report_steps.png", "report_step_length.png", "report_heading.png"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  EXPECT_NE(slurp(dir / "report.md").find("](report_trajectory.png)"), std::string::npos);
}

// pdr_demo_summary on bags it cannot read: exit 1 with the option and the file named (rosbag's
// own messages, "Error reading version line", name neither).
TEST(DemoSummary, AnUnreadableBagIsNamedWithItsOption) {
  const fs::path dir = fs::temp_directory_path() / "pdr_demo_summary_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string empty = (dir / "empty.bag").string();
  const std::string cut = (dir / "cut.bag").string();
  std::ofstream(empty).close();
  std::ofstream(cut) << "#ROSBAG V2.0\n";  // the version line, then nothing
  const std::string out = " --out " + dir.string();
  ToolRun r = runExe(PDR_DEMO_SUMMARY_EXE, "--result " + empty + " --truth " + cut + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--result " + empty + ": cannot read the bag"), std::string::npos)
      << r.output;
  r = runExe(PDR_DEMO_SUMMARY_EXE, "--result " + cut + " --truth " + empty + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--result " + cut + ": cannot read the bag"), std::string::npos)
      << r.output;
  // A readable result bag (with no messages): the truth bag is the one named.
  const std::string valid = (dir / "valid.bag").string();
  rosbag::Bag(valid, rosbag::bagmode::Write).close();
  r = runExe(PDR_DEMO_SUMMARY_EXE, "--result " + valid + " --truth " + cut + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("--truth " + cut + ": cannot read the bag"), std::string::npos)
      << r.output;
  // A folder given as a bag: said so (rosbag's "Error opening file" does not).
  const std::string folder = (dir / "folder.bag").string();
  fs::create_directories(folder);
  r = runExe(PDR_DEMO_SUMMARY_EXE, "--result " + folder + " --truth " + valid + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(
      r.output.find("--result " + folder + ": cannot read the bag: is a folder, not a bag file"),
      std::string::npos)
      << r.output;
  fs::remove_all(dir);
}

// pdr_demo_summary creates --out (nested) and reports a failed write naming the file: the
// tables are small, so a full disk shows only when the file is closed (flushed).
TEST(DemoSummary, CreatesTheOutputFolderAndReportsAFailedWrite) {
  const fs::path dir = tmpDir("demo_summary_out");
  const std::string result = (dir / "result.bag").string();
  const std::string truth = (dir / "truth.bag").string();
  {
    rosbag::Bag bag(result, rosbag::bagmode::Write);
    writeWalk(bag, "", false);
  }
  {
    rosbag::Bag bag(truth, rosbag::bagmode::Write);
    for (int i = 0; i <= 10; ++i) {
      geometry_msgs::PoseStamped p;
      p.header.stamp = ros::Time(100.0 + i);
      p.pose.position.x = 1.0 + 0.5 * i;
      p.pose.orientation.w = 1.0;
      bag.write("truth/pose", p.header.stamp, p);
    }
  }
  const fs::path out = dir / "a" / "b";
  ToolRun r = runExe(PDR_DEMO_SUMMARY_EXE,
                     "--result " + result + " --truth " + truth + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string poses = slurp(out / "poses.csv");
  EXPECT_EQ(std::count(poses.begin(), poses.end(), '\n'), kSteps + 1) << poses;  // header + steps
  EXPECT_TRUE(fs::is_regular_file(out / "steps.csv"));

  const fs::path full = dir / "full";
  fs::create_directories(full);
  fs::create_symlink("/dev/full", full / "steps.csv");
  r = runExe(PDR_DEMO_SUMMARY_EXE,
             "--result " + result + " --truth " + truth + " --out " + full.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find((full / "steps.csv").string() + ": write failed"), std::string::npos)
      << r.output;

  const fs::path through_file = dir / "result.bag" / "out";  // a folder under a regular file
  r = runExe(PDR_DEMO_SUMMARY_EXE,
             "--result " + result + " --truth " + truth + " --out " + through_file.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(through_file.string() + ": cannot create the folder"), std::string::npos)
      << r.output;
  fs::remove_all(dir);
}

}  // namespace
