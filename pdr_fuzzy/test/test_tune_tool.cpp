// Runs the pdr_tune_step_length executable on synthetic steps.csv walks, on bags of step events,
// and on simulated raw IMU walks (bag and CSV) made by pdr_simulate.
#include <gtest/gtest.h>
#include <pdr_msgs/StepEvent.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include "pdr_driver/ros/testing/damaged_bag.h"
#include "pdr_fuzzy/io/steps_csv.h"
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

// Lines of the tool's table: "walk steps true before err% after err%" for `file`.
struct Row {
  int steps = 0;
  double truth = 0, before = 0, before_pct = 0, after = 0, after_pct = 0;
};
Row rowOf(const std::string& out, const std::string& file) {
  Row r;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, file.size(), file) != 0 || line.find(':') == file.size()) continue;
    std::istringstream ls(line.substr(file.size()));
    ls >> r.steps >> r.truth >> r.before >> r.before_pct >> r.after >> r.after_pct;
  }
  return r;
}

bool exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

// Simulates `scenario` (ideal sensor) into a bag; returns the true distance from the truth CSV.
double simulate(const std::string& scenario, int seed, const std::string& bag) {
  const std::string truth = bag + ".truth.csv";
  const std::string cmd = std::string(PDR_SIMULATE) + " --scenario " + scenario + " --errors none" +
                          " --seed " + std::to_string(seed) + " --out " + bag + " --truth " +
                          truth + " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return -1.0;
  std::ifstream in(truth);
  std::string line;
  std::getline(in, line);  // t,length,heading,x,y
  double d = 0.0;
  while (std::getline(in, line)) {
    const size_t a = line.find(',');
    d += std::stod(line.substr(a + 1));
  }
  return d;
}

// Copies the bag's imu/data_raw into a raw IMU CSV (t,ax,ay,az,gx,gy,gz).
size_t bagToCsv(const std::string& bag_path, const std::string& csv) {
  rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery("imu/data_raw"));
  std::ofstream o(csv);
  o.precision(12);
  o << "t,ax,ay,az,gx,gy,gz\n";
  size_t n = 0;
  for (const rosbag::MessageInstance& m : view) {
    const auto imu = m.instantiate<sensor_msgs::Imu>();
    o << imu->header.stamp.toSec() << ',' << imu->linear_acceleration.x << ','
      << imu->linear_acceleration.y << ',' << imu->linear_acceleration.z << ','
      << imu->angular_velocity.x << ',' << imu->angular_velocity.y << ',' << imu->angular_velocity.z
      << '\n';
    ++n;
  }
  return n;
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
  EXPECT_EQ(run("--walk /nonexistent.bag:15 --out x.yaml", &out), 1);
  EXPECT_NE(out.find("/nonexistent.bag: cannot read the bag"), std::string::npos) << out;
  EXPECT_EQ(run("--walk a.csv:10 --out x.yaml --placement belt", &out), 2);
  EXPECT_NE(out.find("--placement 'belt' is not waist or handheld"), std::string::npos) << out;
  EXPECT_EQ(run("--walk a.csv:10 --out x.yaml --frobnicate", &out), 2);
  EXPECT_EQ(run("--walk /nonexistent.csv:10 --out x.yaml", &out), 1);
  EXPECT_NE(out.find("/nonexistent.csv: cannot open"), std::string::npos) << out;
  // --out given twice: refused, not the second one written.
  EXPECT_EQ(run("--walk a.csv:10 --out x.yaml --out y.yaml", &out), 2);
  EXPECT_NE(out.find("--out is given twice ('x.yaml', then 'y.yaml')"), std::string::npos) << out;
  // A folder as the walk (read as an empty CSV, "empty file"), or as the calibration file (an
  // uncaught std::ios_base::failure stopped the tool with an abort).
  const std::string folder = ::testing::TempDir() + "tune_tool_folder.bag";
  std::filesystem::create_directories(folder);
  EXPECT_EQ(run("--walk " + folder + ":10 --out x.yaml", &out), 1);
  EXPECT_NE(out.find(folder + ": is a folder, not a recording"), std::string::npos) << out;
  EXPECT_EQ(run("--walk a.csv:10 --out x.yaml --calibration " + folder, &out), 1);
  EXPECT_NE(out.find(folder + ": is a folder, not a file"), std::string::npos) << out;
  std::filesystem::remove_all(folder);
  // A binary first line (a gzip given as the walk) is quoted with its bytes escaped.
  const std::string binary = ::testing::TempDir() + "tune_tool_binary.csv";
  std::ofstream(binary) << std::string("\x1f\x8b\x08\x00\xff\n", 6);
  EXPECT_EQ(run("--walk " + binary + ":10 --out x.yaml", &out), 1);
  EXPECT_NE(out.find(binary + ":1: header '\\x1f\\x8b\\x08\\x00\\xff' names neither"),
            std::string::npos)
      << out;
  std::remove(binary.c_str());
  // --out naming a walk wrote the tuned base over the recording it was fitted to: refused.
  const std::string walk = ::testing::TempDir() + "tune_tool_walk.csv";
  std::ofstream(walk) << "t,frequency,strength\n1,1.8,1.0\n";
  EXPECT_EQ(run("--walk " + walk + ":10 --out " + walk, &out), 2);
  EXPECT_NE(out.find("--out '" + walk + "' would overwrite the input '" + walk + "'"),
            std::string::npos)
      << out;
  std::ifstream back(walk);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(back), {}),
            "t,frequency,strength\n1,1.8,1.0\n");
  std::remove(walk.c_str());
}

// A damaged bag: a step event whose bytes no longer read as pdr_msgs/StepEvent stopped the tool
// with roscpp's bare "Buffer Overrun"; the error names the bag, the topic and where.
TEST(TuneTool, ADamagedBagIsNamedWithTheTopicAndTheLastGoodMessage) {
  const std::string bag_path = ::testing::TempDir() + "pdr_tune_damaged.bag";
  {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Write);
    for (int i = 0; i < 20; ++i) {
      pdr_msgs::StepEvent e;
      e.header.stamp = ros::Time(50.0 + 0.5 * i);
      e.header.frame_id = i == 0 ? pdr_driver::testing::kDamageMarker : "base_link";
      e.frequency = 1.8;
      e.strength = 1.1;
      bag.write("pdr/step_events", e.header.stamp, e);
    }
  }
  pdr_driver::testing::damageMessageWithText(bag_path);
  std::string out;
  EXPECT_EQ(run("--walk " + bag_path + ":10 --out " + ::testing::TempDir() + "damaged.yaml", &out),
            1)
      << out;
  EXPECT_NE(out.find(bag_path + ": the message on pdr/step_events at 50.000000000 s does not read "
                                "as its type pdr_msgs/StepEvent (Buffer Overrun): is the bag "
                                "damaged? (before the first message)"),
            std::string::npos)
      << out;
  std::remove(bag_path.c_str());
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

// --out in a folder that is not there: "cannot write the rule-base file" / "cannot write" (exit
// 1) after the whole fit; the folder is created, for a rule base and a baseline's parameters.
TEST(TuneTool, TheOutputsFolderIsCreated) {
  std::mt19937 rng(5);
  const std::string dir = ::testing::TempDir() + "pdr_tune_folders";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::string args;
  for (int k = 0; k < 2; ++k) {
    const std::string path = dir + "/walk" + std::to_string(k) + ".csv";
    args += " --walk " + path + ":" + std::to_string(writeWalk(path, 1.6 + 0.4 * k, 0.8, 30, &rng));
  }
  std::string out;
  ASSERT_EQ(run(args + " --out " + dir + "/new/base/me.yaml", &out), 0) << out;
  EXPECT_EQ(loadRuleBase(dir + "/new/base/me.yaml").name, "default_adult_tuned");
  ASSERT_EQ(run(args + " --model kim --out " + dir + "/other/kim.yaml", &out), 0) << out;
  std::ifstream params(dir + "/other/kim.yaml");
  std::string text((std::istreambuf_iterator<char>(params)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("model: kim\nkim_k: "), std::string::npos) << text;
  std::filesystem::remove_all(dir);
}

TEST(TuneTool, ReadsStepEventsFromABag) {
  // A bag as record.launch writes it: pdr/step_events of a walker with true length
  // 0.28 + 0.1 f + 0.12 s; the tool must see the same steps as from the CSV of the same walk.
  std::mt19937 rng(5);
  const std::string dir = ::testing::TempDir();
  std::string bag_args, csv_args;
  const double points[][2] = {{1.5, 0.6}, {1.9, 1.0}, {2.2, 1.4}};
  for (int k = 0; k < 3; ++k) {
    const std::string csv = dir + "/events" + std::to_string(k) + ".csv";
    const double d = writeWalk(csv, points[k][0], points[k][1], 30, &rng);
    const Walk w = readStepsCsv(csv, d);
    const std::string bag_path = dir + "/events" + std::to_string(k) + ".bag";
    {
      rosbag::Bag bag(bag_path, rosbag::bagmode::Write);
      double t = 10.0;
      uint32_t index = 0;
      for (const StepFeatures& f : w.steps) {
        pdr_msgs::StepEvent e;
        t += 1.0 / f.frequency;
        e.header.stamp = ros::Time(t);
        e.index = index++;
        e.frequency = f.frequency;
        e.period = 1.0 / f.frequency;
        e.strength = f.strength;
        e.vertical_p2p = f.vertical_p2p;
        bag.write("pdr/step_events", e.header.stamp, e);
      }
    }
    bag_args += " --walk " + bag_path + ":" + std::to_string(d);
    csv_args += " --walk " + csv + ":" + std::to_string(d);
  }
  std::string from_bag, from_csv;
  ASSERT_EQ(run(bag_args + " --out " + dir + "/bag.yaml", &from_bag), 0) << from_bag;
  ASSERT_EQ(run(csv_args + " --out " + dir + "/csv.yaml", &from_csv), 0) << from_csv;
  EXPECT_NE(from_bag.find("events0.bag: bag, 30 step events on pdr/step_events"), std::string::npos)
      << from_bag;
  for (int k = 0; k < 3; ++k) {
    const Row b = rowOf(from_bag, dir + "/events" + std::to_string(k) + ".bag");
    const Row c = rowOf(from_csv, dir + "/events" + std::to_string(k) + ".csv");
    EXPECT_EQ(b.steps, 30);
    EXPECT_NEAR(b.before, c.before, 2e-3);  // the CSV rounds the features to 6 digits
    EXPECT_NEAR(b.after, c.after, 2e-3);
  }
  std::string out;
  EXPECT_EQ(run(" --walk " + dir + "/events0.bag:10 --steps-topic other --imu-topic none --out " +
                    dir + "/x.yaml",
                &out),
            1);
  EXPECT_NE(out.find("no messages on other nor on none"), std::string::npos) << out;
}

TEST(TuneTool, TunesFromSimulatedRawImuBagsAndCsv) {
  if (!exists(PDR_SIMULATE)) {
    std::printf("[ SKIP ] %s not built\n", PDR_SIMULATE);
    GTEST_SKIP() << PDR_SIMULATE << " not built";
  }
  // Two walks recorded as raw IMU (imu/data_raw at 100 Hz): 50 steps of 60 cm and of 90 cm.
  const std::string dir = ::testing::TempDir();
  const std::string walks[] = {dir + "/sim60.bag", dir + "/sim90.bag"};
  const double d60 = simulate("straight_60cm", 1, walks[0]);
  const double d90 = simulate("straight_90cm", 1, walks[1]);
  ASSERT_GT(d60, 0.0) << "pdr_simulate failed";
  ASSERT_GT(d90, 0.0) << "pdr_simulate failed";
  EXPECT_NEAR(d60, 30.0, 0.5);
  EXPECT_NEAR(d90, 45.0, 0.5);
  const std::string args = " --walk " + walks[0] + ":" + std::to_string(d60) + " --walk " +
                           walks[1] + ":" + std::to_string(d90) + " --walker-height 1.75";
  std::string out;
  ASSERT_EQ(run(args + " --out " + dir + "/sim.yaml", &out), 0) << out;
  std::printf("%s", out.c_str());
  EXPECT_NE(out.find("sim60.bag: bag, imu/data_raw: "), std::string::npos) << out;
  const Row r60 = rowOf(out, walks[0]), r90 = rowOf(out, walks[1]);
  // The pipeline finds (nearly) all 50 steps; tuning brings both distances within 2 %.
  EXPECT_GE(r60.steps, 47);
  EXPECT_GE(r90.steps, 47);
  EXPECT_LT(std::abs(r60.after_pct), 2.0) << out;
  EXPECT_LT(std::abs(r90.after_pct), 2.0) << out;
  EXPECT_LE(std::abs(r60.after_pct) + std::abs(r90.after_pct),
            std::abs(r60.before_pct) + std::abs(r90.before_pct));
  // The same walks as raw IMU CSV files: the same steps, the same tuned base.
  const std::string csvs[] = {dir + "/sim60.csv", dir + "/sim90.csv"};
  ASSERT_GT(bagToCsv(walks[0], csvs[0]), 1000u);
  ASSERT_GT(bagToCsv(walks[1], csvs[1]), 1000u);
  std::string csv_out;
  ASSERT_EQ(run(" --walk " + csvs[0] + ":" + std::to_string(d60) + " --walk " + csvs[1] + ":" +
                    std::to_string(d90) + " --walker-height 1.75 --out " + dir + "/sim_csv.yaml",
                &csv_out),
            0)
      << csv_out;
  EXPECT_NE(csv_out.find("sim60.csv: CSV of raw IMU samples, "), std::string::npos) << csv_out;
  const Row c60 = rowOf(csv_out, csvs[0]), c90 = rowOf(csv_out, csvs[1]);
  EXPECT_EQ(c60.steps, r60.steps);
  EXPECT_EQ(c90.steps, r90.steps);
  EXPECT_NEAR(c60.after, r60.after, 0.01);
  EXPECT_NEAR(c90.after, r90.after, 0.01);
  // A raw IMU CSV with a bad number names the file, line and column.
  {
    std::ofstream bad(dir + "/bad_imu.csv");
    bad << "t,ax,ay,az\n0.00,0,0,9.81\n0.01,0,zero,9.81\n";
  }
  EXPECT_EQ(run(" --walk " + dir + "/bad_imu.csv:10 --out " + dir + "/x.yaml", &out), 1);
  EXPECT_NE(out.find("bad_imu.csv:3: column ay: 'zero' is not a finite number"), std::string::npos)
      << out;
}
