// For the tests of the bag readers: a bag of IMU messages, and one message of it damaged as a
// disk damages it (a bag cut short is std::filesystem::resize_file's).
#pragma once

#include <rosbag/bag.h>
#include <sensor_msgs/Imu.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace pdr_driver {
namespace testing {

// The text damageMessageWithText looks for.
constexpr const char* kDamageMarker = "damaged_here";

// n sensor_msgs/Imu at rest (9.81 m/s^2 up) on imu/data_raw at t0, t0 + dt, ...; message
// `marked` carries kDamageMarker as its frame_id (the others "imu_link").
inline void writeImuBag(const std::string& path, int n, double t0, double dt, int marked) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (int i = 0; i < n; ++i) {
    sensor_msgs::Imu m;
    m.header.stamp = ros::Time(t0 + dt * i);
    m.header.frame_id = i == marked ? kDamageMarker : "imu_link";
    m.linear_acceleration.z = 9.81;
    bag.write("imu/data_raw", m.header.stamp, m);
  }
}

// The one message whose text field (a header's frame_id, say) is `marker`, in an uncompressed
// bag: the field's 4-byte length before the marker is overwritten with 0xFFFFFFFF, so the
// message no longer reads as its type (roscpp: "Buffer Overrun"). Throws when the marker is not
// there once, after its length.
inline void damageMessageWithText(const std::string& bag_path,
                                  const std::string& marker = kDamageMarker) {
  std::string bytes;
  {
    std::ifstream in(bag_path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::size_t at = bytes.find(marker);
  if (at == std::string::npos || at < 4 || bytes.find(marker, at + 1) != std::string::npos)
    throw std::runtime_error(bag_path + ": '" + marker + "' is not in the bag once");
  std::uint32_t length = 0;
  for (int k = 0; k < 4; ++k)
    length |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at - 4 + k])) << (8 * k);
  if (length != marker.size())
    throw std::runtime_error(bag_path + ": '" + marker + "' does not follow its length");
  std::fstream out(bag_path, std::ios::binary | std::ios::in | std::ios::out);
  out.seekp(static_cast<std::streamoff>(at - 4));
  out.write("\xff\xff\xff\xff", 4);
  if (!out) throw std::runtime_error(bag_path + ": cannot write");
}

}  // namespace testing
}  // namespace pdr_driver
