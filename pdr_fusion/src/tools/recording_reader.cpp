#include "recording_reader.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace pdr_fusion {
namespace tools {

std::size_t readCsv(const std::string& path, const std::function<void(const ImuSample&)>& sink) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ":1: empty file, no header");
  std::map<std::string, int> col;
  {
    std::stringstream ss(line);
    std::string name;
    int i = 0;
    while (std::getline(ss, name, ',')) {
      while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
      while (!name.empty() && name.front() == ' ') name.erase(0, 1);
      col[name] = i++;
    }
  }
  for (const char* r : {"t", "ax", "ay", "az"}) {
    if (!col.count(r)) throw std::runtime_error(path + ":1: header has no column '" + r + "'");
  }
  const bool gyro = col.count("gx") && col.count("gy") && col.count("gz");
  const bool mag = col.count("mx") && col.count("my") && col.count("mz");
  std::size_t n = 0;
  long line_no = 1;
  std::vector<std::string> fields;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    fields.clear();
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) fields.push_back(f);
    auto get = [&](const char* name) {
      const int c = col.at(name);
      if (c >= static_cast<int>(fields.size())) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": missing field '" + name +
                                 "'");
      }
      const char* s = fields[c].c_str();
      char* end = nullptr;
      const double v = std::strtod(s, &end);
      if (end == s) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": field '" + name +
                                 "' = '" + fields[c] + "' is not a number");
      }
      return v;
    };
    ImuSample x;
    x.t = get("t");
    x.accel = Eigen::Vector3d(get("ax"), get("ay"), get("az"));
    if (gyro) x.gyro = Eigen::Vector3d(get("gx"), get("gy"), get("gz"));
    if (mag) x.mag = Eigen::Vector3d(get("mx"), get("my"), get("mz"));
    sink(x);
    ++n;
  }
  return n;
}

std::size_t readBag(const std::string& path, const std::string& imu_topic,
                    const std::string& mag_topic, const std::function<void(const ImuSample&)>& sink,
                    const std::function<void(double fraction)>& progress) {
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{imu_topic, mag_topic}));
  const double t0 = view.getBeginTime().toSec();
  const double span = std::max(1e-9, view.getEndTime().toSec() - t0);
  std::size_t n = 0;
  std::optional<sensor_msgs::MagneticField> last_mag;
  for (const rosbag::MessageInstance& m : view) {
    if (auto mag = m.instantiate<sensor_msgs::MagneticField>()) {
      last_mag = *mag;
      continue;
    }
    auto imu = m.instantiate<sensor_msgs::Imu>();
    if (!imu) continue;
    ImuSample x;
    x.t = imu->header.stamp.toSec();
    x.accel = Eigen::Vector3d(imu->linear_acceleration.x, imu->linear_acceleration.y,
                              imu->linear_acceleration.z);
    if (imu->angular_velocity_covariance[0] != -1.0) {
      x.gyro = Eigen::Vector3d(imu->angular_velocity.x, imu->angular_velocity.y,
                               imu->angular_velocity.z);
    }
    if (last_mag && std::abs((last_mag->header.stamp - imu->header.stamp).toSec()) < 0.1) {
      x.mag = Eigen::Vector3d(last_mag->magnetic_field.x, last_mag->magnetic_field.y,
                              last_mag->magnetic_field.z);
    }
    sink(x);
    if (++n % 1000 == 0 && progress) progress((m.getTime().toSec() - t0) / span);
  }
  if (n == 0) throw std::runtime_error(path + ": no sensor_msgs/Imu on " + imu_topic);
  return n;
}

}  // namespace tools
}  // namespace pdr_fusion
