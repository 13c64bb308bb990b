// ~heading/mag_offset_store on the real attitude_node (the program, against the rostest's
// master): a simulated phone walk (simulated_phone_walk.h) whose magnetometer carries a known
// offset is published on imu/data_raw and imu/mag with ~heading/mag_hard_iron running and a store
// that is not there yet; the node writes its running estimate into it every
// ~heading/mag_offset_store_interval of data and when it is stopped (SIGINT), and that estimate
// is the offset in x and y (a flat phone does not excite z). A second start on the same store
// reads it: its diagnostics show that offset, from the store, at the first sample. A store
// whose folder cannot be made is an error logged at write time, not a crash.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>

#include "pdr_fusion/calibration/mag_offset_file.h"
#include "simulated_phone_walk.h"

namespace {

namespace fs = std::filesystem;

const Eigen::Vector3d kOffset(13e-6, -27e-6, 8e-6);  // [T] the phone's own field
const std::string kAttitude = PDR_DEVEL_LIB "/pdr_fusion/attitude_node";

std::string readText(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// attitude_node as `name` with `args`, its output into a log file, until stop().
class NodeProcess {
 public:
  NodeProcess(const std::string& name, const std::string& args)
      : log_(::testing::TempDir() + "mag_offset_store_" + name + ".log") {
    const std::string cmd =
        "exec " + kAttitude + " __name:=" + name + " " + args + " > " + log_ + " 2>&1";
    pid_ = fork();
    if (pid_ == 0) {
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  // SIGINT, as roslaunch and Ctrl-C stop it; the exit status (-1: killed after 20 s).
  int stop() {
    kill(pid_, SIGINT);
    for (int i = 0; i < 200; ++i) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_)
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      ros::WallDuration(0.1).sleep();
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    return -1;
  }
  std::string log() const { return readText(log_); }

 private:
  std::string log_;
  pid_t pid_ = -1;
};

template <typename Vector3Msg>
void copy(const Eigen::Vector3d& v, Vector3Msg& m) {
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
}

// Publishes the walk on imu/data_raw and imu/mag, stamped from now on, and follows the node's
// imu/data and diagnostics.
class Feeder {
 public:
  Feeder() {
    imu_pub_ = nh_.advertise<sensor_msgs::Imu>("imu/data_raw", 200);
    mag_pub_ = nh_.advertise<sensor_msgs::MagneticField>("imu/mag", 200);
    out_sub_ = nh_.subscribe("imu/data", 200, &Feeder::onOutput, this);
    diag_sub_ = nh_.subscribe("/diagnostics", 50, &Feeder::onDiagnostics, this);
  }

  // Waits until a node subscribes to both inputs.
  bool waitForNode() {
    for (int i = 0; i < 200; ++i) {
      if (imu_pub_.getNumSubscribers() > 0 && mag_pub_.getNumSubscribers() > 0) return true;
      ros::WallDuration(0.05).sleep();
    }
    return false;
  }

  // After a node stopped: its subscriptions gone (the next node's are then its own).
  void waitForNodeGone() {
    for (int i = 0; i < 200; ++i) {
      if (imu_pub_.getNumSubscribers() == 0 && mag_pub_.getNumSubscribers() == 0) return;
      ros::WallDuration(0.05).sleep();
    }
  }

  // samples[0, count), `pause` [s] wall time apart: the node kept within 0.5 s of data behind
  // (its queues hold 2 s).
  void publish(const std::vector<pdr_fusion::ImuSample>& samples, std::size_t count,
               double pause = 0.001) {
    const ros::Time base = ros::Time::now();
    last_out_ = -1.0;
    for (std::size_t k = 0; k < std::min(count, samples.size()); ++k) {
      const pdr_fusion::ImuSample& s = samples[k];
      const ros::Time stamp = base + ros::Duration(s.t);
      sensor_msgs::MagneticField m;
      m.header.stamp = stamp;
      copy(*s.mag, m.magnetic_field);
      mag_pub_.publish(m);
      sensor_msgs::Imu imu;
      imu.header.stamp = stamp;
      copy(s.accel, imu.linear_acceleration);
      copy(*s.gyro, imu.angular_velocity);
      imu_pub_.publish(imu);
      ros::WallDuration(pause).sleep();
      const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(2.0);
      while (last_out_ >= 0.0 && stamp.toSec() - last_out_ > 0.5 && ros::WallTime::now() < give_up)
        ros::WallDuration(0.001).sleep();
    }
    ros::WallDuration(0.5).sleep();
  }

  // The value of `key` in node `name`'s attitude status, "" before one came.
  std::string diagnostic(const std::string& name, const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    return values_[name + "|" + key];
  }
  void clearDiagnostics() {
    std::lock_guard<std::mutex> lock(mutex_);
    values_.clear();
  }

 private:
  void onOutput(const sensor_msgs::Imu::ConstPtr& m) { last_out_ = m->header.stamp.toSec(); }
  void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& status : m->status) {
      const std::string node = status.name.substr(0, status.name.find(':'));
      for (const auto& kv : status.values) {
        // The first value a node reported under a key is kept.
        values_.emplace(node + "|" + kv.key, kv.value);
      }
    }
  }

  ros::NodeHandle nh_;
  ros::Publisher imu_pub_, mag_pub_;
  ros::Subscriber out_sub_, diag_sub_;
  std::atomic<double> last_out_{-1.0};
  std::mutex mutex_;
  std::map<std::string, std::string> values_;
};

const std::string kRunning =
    "_placement:=handheld _heading/use_magnetometer:=true _heading/mag_hard_iron:=running ";

TEST(MagOffsetStore, TheRunningEstimateIsKeptAndReadOnTheNextStart) {
  const std::string dir = ::testing::TempDir() + "mag_offset_store_node";
  fs::remove_all(dir);
  const std::string store = dir + "/phones/phone.yaml";  // neither it nor its folder there yet
  const auto walk = pdr_localization::simulatedPhoneWalk(kOffset, 2);
  const double seconds = walk.back().t - walk.front().t;
  Feeder feeder;

  // First use: started without an offset; written every 10 s of data once the estimate is
  // known, and at SIGINT.
  NodeProcess first("store_first", kRunning + "_heading/mag_offset_store:=" + store +
                                       " _heading/mag_offset_store_interval:=10");
  ASSERT_TRUE(feeder.waitForNode()) << first.log();
  feeder.publish(walk, walk.size());
  ASSERT_GT(seconds, 50.0);
  // Written while it runs (what a crash would leave).
  ASSERT_TRUE(fs::exists(store)) << first.log();
  const std::string during = readText(store);
  EXPECT_EQ(feeder.diagnostic("store_first", "magnetometer offset store").rfind(store, 0), 0u);
  EXPECT_EQ(first.stop(), 0) << first.log();
  feeder.waitForNodeGone();
  const std::string log = first.log();
  EXPECT_NE(log.find("parameter /store_first/heading/mag_offset_store: " + store +
                     " is not there yet (the store's first use): starting without a known offset"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("uT written to " + store), std::string::npos) << log;
  const Eigen::Vector3d kept = pdr_fusion::calibration::readMagOffsetFile(store).offset;
  std::printf(
      "[ FIGURE ] simulated phone, two laps (%.0f s), hard iron (%.2f, %.2f, %.2f) uT: "
      "the store holds (%.2f, %.2f, %.2f) uT after SIGINT\n",
      seconds, kOffset.x() * 1e6, kOffset.y() * 1e6, kOffset.z() * 1e6, kept.x() * 1e6,
      kept.y() * 1e6, kept.z() * 1e6);
  EXPECT_NEAR(kept.x(), kOffset.x(), 0.5e-6);
  EXPECT_NEAR(kept.y(), kOffset.y(), 0.5e-6);
  // The last write was the one at the end (the comment names the time of data it was made at).
  EXPECT_NE(readText(store), during);

  // The second start reads it: the offset in use from the first sample is the stored one.
  feeder.clearDiagnostics();
  NodeProcess second("store_second", kRunning + "_heading/mag_offset_store:=" + store);
  ASSERT_TRUE(feeder.waitForNode()) << second.log();
  feeder.publish(walk, 300, 0.01);  // 3 s (100 Hz) as they come: diagnostics after 1 s
  const std::string in_use =
      feeder.diagnostic("store_second", "magnetometer hard-iron offset [uT]");
  EXPECT_EQ(second.stop(), 0) << second.log();
  char expected[96];
  std::snprintf(expected, sizeof expected, "%.2f %.2f %.2f", kept.x() * 1e6, kept.y() * 1e6,
                kept.z() * 1e6);
  EXPECT_EQ(in_use,
            std::string(expected) + " (running estimate, started from store file " + store + ")")
      << second.log();
  EXPECT_EQ(second.log().find("is not there yet"), std::string::npos) << second.log();
}

TEST(MagOffsetStore, AFolderThatCannotBeMadeIsAnErrorAtWriteTimeNotACrash) {
  const std::string dir = ::testing::TempDir() + "mag_offset_store_blocked";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir + "/file") << "x";
  const std::string store = dir + "/file/phone.yaml";
  ros::param::set("/store_blocked/heading/mag_offset", std::vector<double>{1e-5, -2e-5, 0.0});
  Feeder feeder;
  // Known from the first sample (the start given): due after 1 s of data, and at the end.
  NodeProcess node("store_blocked", kRunning + "_heading/mag_offset_store:=" + store +
                                        " _heading/mag_offset_store_interval:=1");
  ASSERT_TRUE(feeder.waitForNode()) << node.log();
  feeder.publish(pdr_localization::simulatedPhoneWalk(kOffset, 1), 200);  // 2 s
  EXPECT_EQ(node.stop(), 0) << node.log();
  const std::string log = node.log(), error = "attitude_node: the hard-iron offset store: " + dir +
                                              "/file: cannot create the folder";
  int errors = 0;
  for (auto at = log.find(error); at != std::string::npos; at = log.find(error, at + 1)) {
    EXPECT_NE(log.rfind("ERROR", at), std::string::npos) << log;
    ++errors;
  }
  EXPECT_GE(errors, 2) << log;  // while it runs (ROS_ERROR) and at the end
  EXPECT_FALSE(fs::exists(store));
  ros::param::del("/store_blocked");
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_mag_offset_store");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
