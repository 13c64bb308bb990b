// Running the pdr_import executable from a test (PDR_IMPORT_EXE), naming its temporary files and
// reading the bag it wrote.
#pragma once

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/FluidPressure.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>
#include <std_msgs/String.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace pdr_import_test {

struct ToolRun {
  int status;
  std::string output;  // stdout and stderr
};

inline ToolRun run(const std::string& args) {
  const std::string cmd = std::string(PDR_IMPORT_EXE) + " " + args + " 2>&1";
  ToolRun r{-1, ""};
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) r.output += buf;
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// A fresh name in /tmp ending in `suffix` (no file made).
inline std::string tempPath(const char* suffix) {
  char name[] = "/tmp/pdr_importXXXXXX";
  const int fd = mkstemp(name);
  ::close(fd);
  std::remove(name);
  return std::string(name) + suffix;
}

// What a bag pdr_import wrote holds: its messages by type, how many on each topic, and whether
// every message's bag time equals its header stamp.
struct Bag {
  std::vector<sensor_msgs::Imu> imu;
  std::vector<sensor_msgs::MagneticField> mag;
  std::vector<sensor_msgs::FluidPressure> pressure;
  std::string info;  // import/info
  std::map<std::string, std::size_t> topics;
  bool stamps_are_bag_times = true;
};

inline Bag readBag(const std::string& path) {
  Bag b;
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  for (const auto& m : rosbag::View(bag)) {
    ++b.topics[m.getTopic()];
    ros::Time stamp = m.getTime();
    if (auto imu = m.instantiate<sensor_msgs::Imu>()) {
      b.imu.push_back(*imu);
      stamp = imu->header.stamp;
    } else if (auto f = m.instantiate<sensor_msgs::MagneticField>()) {
      b.mag.push_back(*f);
      stamp = f->header.stamp;
    } else if (auto p = m.instantiate<sensor_msgs::FluidPressure>()) {
      b.pressure.push_back(*p);
      stamp = p->header.stamp;
    } else if (auto s = m.instantiate<std_msgs::String>()) {
      b.info = s->data;
    }
    b.stamps_are_bag_times = b.stamps_are_bag_times && stamp == m.getTime();
  }
  return b;
}

}  // namespace pdr_import_test
