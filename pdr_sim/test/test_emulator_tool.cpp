// imu_emulator as a user runs it, on bad and unusual inputs: a folder, a missing file or a bag
// without IMU messages given as --bag stop it naming the path; a bag of an accelerometer-only
// recording (angular_velocity_covariance[0] = -1, the driver's and the importer's mark) is
// streamed with zero rates, which a device would report as real, so it says how many.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/String.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "pdr_driver/ros/testing/damaged_bag.h"

namespace fs = std::filesystem;

namespace {

struct ToolRun {
  int status;
  std::string output;
};

ToolRun runEmulator(const std::string& args) {
  ToolRun r{-1, ""};
  std::unique_ptr<FILE, int (*)(FILE*)> p(
      popen((std::string(PDR_IMU_EMULATOR_EXE) + " " + args + " 2>&1").c_str(), "r"), pclose);
  char buf[512];
  while (fgets(buf, sizeof buf, p.get())) r.output += buf;
  const int raw = pclose(p.release());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

fs::path tmpDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("pdr_emulator_tool_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// `n` samples at 100 Hz on imu/data_raw; `without_rate` of them (the first) marked as having no
// rate.
void writeImuBag(const fs::path& path, int n, int without_rate) {
  rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
  for (int i = 0; i < n; ++i) {
    sensor_msgs::Imu m;
    m.header.stamp = ros::Time(100.0 + 0.01 * i);
    m.linear_acceleration.z = 9.81;
    if (i < without_rate) m.angular_velocity_covariance[0] = -1.0;
    bag.write("imu/data_raw", m.header.stamp, m);
  }
}

// A damaged bag (one message's bytes overwritten, then the bag cut short) stops the emulator
// before it streams, naming the bag, the topic and the last good message (roscpp alone said
// "Buffer Overrun").
TEST(EmulatorTool, ADamagedBagIsNamedWithTheTopicAndTheLastGoodMessage) {
  const fs::path path = tmpDir("damaged") / "damaged.bag";
  pdr_driver::testing::writeImuBag(path.string(), 50, 100.0, 0.01, 30);
  const std::uintmax_t size = fs::file_size(path);
  pdr_driver::testing::damageMessageWithText(path.string());
  ToolRun r = runEmulator("--bag " + path.string() + " --pty");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(path.string() +
                          ": the message on imu/data_raw at 100.300000000 s does not read as its "
                          "type sensor_msgs/Imu (Buffer Overrun): is the bag damaged? (the last "
                          "good message: imu/data_raw at 100.290000000 s)"),
            std::string::npos)
      << r.output;
  fs::resize_file(path, size / 2);
  r = runEmulator("--bag " + path.string() + " --pty");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(path.string() + ": cannot read the bag (before the first message): "),
            std::string::npos)
      << r.output;
}

TEST(EmulatorTool, BadBagsAreNamed) {
  const fs::path dir = tmpDir("bad");
  const fs::path folder = dir / "recording.bag";
  fs::create_directories(folder);
  ToolRun r = runEmulator("--bag " + folder.string() + " --pty");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(folder.string() + ": cannot read the bag: is a folder, not a bag file"),
            std::string::npos)
      << r.output;

  const fs::path missing = dir / "missing.bag";
  r = runEmulator("--bag " + missing.string() + " --pty");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(missing.string() + ": cannot read the bag"), std::string::npos)
      << r.output;

  const fs::path no_imu = dir / "no_imu.bag";
  {
    rosbag::Bag bag(no_imu.string(), rosbag::bagmode::Write);
    std_msgs::String s;
    s.data = "not an IMU";
    bag.write("chatter", ros::Time(1.0), s);
  }
  r = runEmulator("--bag " + no_imu.string() + " --pty");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(no_imu.string() + ": no sensor_msgs/Imu on imu/data_raw"),
            std::string::npos)
      << r.output;
}

// --link naming the bag played: the symbolic link to the pseudo-terminal replaced the bag and was
// removed at the end, so the recording was gone. Refused before anything is opened.
TEST(EmulatorTool, TheLinkOverTheBagIsRefused) {
  const fs::path dir = tmpDir("link_over_bag");
  const fs::path bag = dir / "walk.bag";
  writeImuBag(bag, 50, 0);
  const auto size = fs::file_size(bag);
  const ToolRun r = runEmulator("--bag " + bag.string() + " --pty --speed 100 --link " +
                                (dir / "." / "walk.bag").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--link '" + (dir / "." / "walk.bag").string() +
                          "' would overwrite the input '" + bag.string() + "'"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::is_symlink(bag));
  EXPECT_EQ(fs::file_size(bag), size);
}

TEST(EmulatorTool, AnAccelerometerOnlyBagIsStreamedWithZeroRatesAndSaysSo) {
  const fs::path dir = tmpDir("accel_only");
  const fs::path bag = dir / "accel_only.bag";
  writeImuBag(bag, 50, 30);
  // 0.5 s of samples at 100 x speed: no reader on the pseudo-terminal, the bytes are lost unread.
  const ToolRun r = runEmulator("--bag " + bag.string() + " --pty --speed 100");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(bag.string() +
                          ": 30 of 50 samples have no rate (angular_velocity_covariance[0] = "
                          "-1): streamed as zero rates"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("imu_emulator: done: 50 periods sent"), std::string::npos) << r.output;

  const fs::path full = dir / "with_rates.bag";
  writeImuBag(full, 50, 0);
  const ToolRun ok = runEmulator("--bag " + full.string() + " --pty --speed 100");
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_EQ(ok.output.find("have no rate"), std::string::npos) << ok.output;
}

}  // namespace
