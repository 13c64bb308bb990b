// pdr_driver/ros/bag_input.h on bags written here and then damaged as a disk or a cut copy
// damages them: every failure names the bag, a damaged message its topic, time and type and the
// last message read before it.
#include <gtest/gtest.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/MagneticField.h>

#include <filesystem>
#include <string>

#include "pdr_driver/ros/bag_input.h"
#include "pdr_driver/ros/testing/damaged_bag.h"

namespace {

// IMU messages at 10.0, 10.1, ... s on imu/data_raw, each followed 0.05 s later by a field on
// imu/mag; the IMU message `damaged` (if any) carries the marker the damage is aimed at.
std::string writeBag(const std::string& name, int damaged) {
  const std::string path = ::testing::TempDir() + name;
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (int i = 0; i < 10; ++i) {
    sensor_msgs::Imu m;
    m.header.stamp = ros::Time(10.0 + 0.1 * i);
    m.header.frame_id = i == damaged ? pdr_driver::testing::kDamageMarker : "imu_link";
    bag.write("imu/data_raw", m.header.stamp, m);
    sensor_msgs::MagneticField f;
    f.header.stamp = ros::Time(10.05 + 0.1 * i);
    bag.write("imu/mag", f.header.stamp, f);
  }
  return path;
}

// Reads the bag's IMU messages through one reader (the fields are of another type: not read);
// returns how many were read, and the error text in *error ("" when none).
int readImu(const std::string& path, std::string* error) {
  error->clear();
  int n = 0;
  try {
    rosbag::Bag bag;
    pdr_driver::openBagForReading(bag, path);
    pdr_driver::BagMessageReader reader(path);
    for (const rosbag::MessageInstance& m : rosbag::View(bag))
      if (reader.as<sensor_msgs::Imu>(m)) ++n;
  } catch (const pdr_driver::BagReadError& e) {
    *error = e.what();
  }
  return n;
}

TEST(BagInput, AnUndamagedBagReadsWhole) {
  const std::string path = writeBag("bag_input_whole.bag", -1);
  std::string error;
  EXPECT_EQ(readImu(path, &error), 10);
  EXPECT_EQ(error, "");
  std::filesystem::remove(path);
}

// roscpp alone says "Buffer Overrun". The last good message is the last IMU message read, not the
// field between it and the damaged one (a message of another type is not read).
TEST(BagInput, ADamagedMessageNamesTheBagTheTopicAndTheLastGoodMessage) {
  const std::string path = writeBag("bag_input_damaged.bag", 5);
  pdr_driver::testing::damageMessageWithText(path);
  std::string error;
  EXPECT_EQ(readImu(path, &error), 5);
  EXPECT_EQ(error, path +
                       ": the message on imu/data_raw at 10.500000000 s does not read as its type "
                       "sensor_msgs/Imu (Buffer Overrun): is the bag damaged? (the last good "
                       "message: imu/data_raw at 10.400000000 s)");
  std::filesystem::remove(path);
}

TEST(BagInput, ADamagedFirstMessageIsBeforeTheFirstMessage) {
  const std::string path = writeBag("bag_input_damaged_first.bag", 0);
  pdr_driver::testing::damageMessageWithText(path);
  std::string error;
  EXPECT_EQ(readImu(path, &error), 0);
  EXPECT_EQ(error, path +
                       ": the message on imu/data_raw at 10.000000000 s does not read as its type "
                       "sensor_msgs/Imu (Buffer Overrun): is the bag damaged? (before the first "
                       "message)");
  std::filesystem::remove(path);
}

// A bag's index is at its end: one cut short anywhere cannot be opened, nothing is read.
TEST(BagInput, ABagCutShortIsRefusedBeforeTheFirstMessage) {
  const std::string path = writeBag("bag_input_cut.bag", -1);
  const std::uintmax_t size = std::filesystem::file_size(path);
  for (const std::uintmax_t keep : {size - 1, size / 2, std::uintmax_t{200}}) {
    std::filesystem::resize_file(path, keep);
    std::string error;
    EXPECT_EQ(readImu(path, &error), 0) << keep;
    EXPECT_EQ(error.rfind(path + ": cannot read the bag (before the first message): ", 0), 0u)
        << keep << ": " << error;
  }
  std::filesystem::remove(path);
}

TEST(BagInput, AFolderOrAMissingFileIsNamed) {
  const std::string folder = ::testing::TempDir() + "bag_input_folder.bag";
  std::filesystem::create_directories(folder);
  std::string error;
  readImu(folder, &error);
  EXPECT_EQ(error, folder + ": cannot read the bag: is a folder, not a bag file");
  std::filesystem::remove(folder);
  const std::string missing = ::testing::TempDir() + "bag_input_missing.bag";
  readImu(missing, &error);
  EXPECT_EQ(error.rfind(missing + ": cannot read the bag: ", 0), 0u) << error;
  EXPECT_EQ(error.find("before the first message"), std::string::npos) << error;
}

}  // namespace
