// Opening a recorded bag for reading, shared by the tools that read one (pdr_offline,
// pdr_calibrate, pdr_tune, imu_emulator, pdr report, pdr demo-summary). A folder given as the bag
// gets its own wording here: rosbag's for it names neither the cause nor, from every caller, the
// path.
#pragma once

#include <rosbag/bag.h>

#include <filesystem>
#include <string>

namespace pdr_driver {

// bag.open(path, Read); a folder is refused first, as rosbag::BagException("is a folder, not a
// bag file"), so that each caller's handler for rosbag's errors puts the path before it.
inline void openBagForReading(rosbag::Bag& bag, const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw rosbag::BagException("is a folder, not a bag file");
  }
  bag.open(path, rosbag::bagmode::Read);
}

}  // namespace pdr_driver
