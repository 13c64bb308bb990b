// Reading a recorded bag, shared by the tools that read one (pdr_offline, pdr_calibrate,
// pdr_tune_step_length, imu_emulator, pdr report, pdr demo-summary): rosbag's and roscpp's own
// errors name neither the file nor, for a damaged record, the topic or where in the bag
// ("Error reading version line", "Buffer Overrun"). Here every failure throws BagReadError
// whose text starts with the bag's path:
//   PATH: cannot read the bag: is a folder, not a bag file
//   PATH: cannot read the bag (before the first message): Error reading from file: ...
//   PATH: the message on TOPIC at T s does not read as its type TYPE (Buffer Overrun): is the
//     bag damaged? (the last good message: TOPIC at T s | before the first message)
#pragma once

#include <ros/exception.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cstdio>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>

namespace pdr_driver {

class BagReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// bag.open(path, Read). A folder is refused first (rosbag's words for it name neither the cause
// nor the path); a file rosbag cannot open (not a bag, cut short: its index is at the end) is
// "before the first message".
inline void openBagForReading(rosbag::Bag& bag, const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw BagReadError(path + ": cannot read the bag: is a folder, not a bag file");
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    const bool exists = std::filesystem::exists(path, ec);
    throw BagReadError(path + ": cannot read the bag" +
                       (exists ? " (before the first message): " : ": ") + e.what());
  }
}

// The messages of a bag opened from `path`, instantiated so that one that does not read - roscpp's
// "Buffer Overrun" when its bytes are not its type's, rosbag's error for a damaged record or
// chunk, a length field asking for more memory than there is - throws BagReadError naming the
// bag, the message's topic, time and type, and the last message this reader read (or "before the
// first message"). One reader per pass over a view, so that "last" is the previous one read.
class BagMessageReader {
 public:
  explicit BagMessageReader(std::string path) : path_(std::move(path)) {}

  // m as an M; null when m is of another type (nothing read).
  template <typename M>
  boost::shared_ptr<M> as(const rosbag::MessageInstance& m) {
    boost::shared_ptr<M> out;
    try {
      out = m.instantiate<M>();
    } catch (const ros::Exception& e) {  // rosbag::BagException and roscpp's stream errors
      throw damaged(m, e.what());
    } catch (const std::bad_alloc&) {
      throw damaged(m, "a length beyond the memory");
    } catch (const std::length_error& e) {
      throw damaged(m, std::string("a length out of range: ") + e.what());
    }
    if (out) {
      last_topic_ = &m.getTopic();
      last_time_ = m.getTime();
    }
    return out;
  }

 private:
  static std::string seconds(const ros::Time& t) {
    char at[32];
    std::snprintf(at, sizeof at, "%.9f", t.toSec());
    return at;
  }

  BagReadError damaged(const rosbag::MessageInstance& m, const std::string& what) const {
    const std::string last = last_topic_ == nullptr ? std::string("before the first message")
                                                    : "the last good message: " + *last_topic_ +
                                                          " at " + seconds(last_time_) + " s";
    return BagReadError(path_ + ": the message on " + m.getTopic() + " at " + seconds(m.getTime()) +
                        " s does not read as its type " + m.getDataType() + " (" + what +
                        "): is the bag damaged? (" + last + ")");
  }

  std::string path_;
  const std::string* last_topic_ = nullptr;  // the connection's, alive as long as the bag
  ros::Time last_time_;
};

}  // namespace pdr_driver
