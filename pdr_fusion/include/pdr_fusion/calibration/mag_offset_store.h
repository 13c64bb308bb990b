// A phone's hard-iron offset kept live across sessions (the attitude node's
// ~heading/mag_offset_store): the file of mag_offset_file.h, read at the start when it is there
// (its offset, the median of its last runs, is the session's start), and written with the
// running estimate every `interval` seconds of data while the estimate is known (a crash loses at
// most that much) and once more at the end: the session is the store's newest run (addRun, the
// last `keep` runs kept), each write replacing the session's estimate with the later one. Each
// write creates the file's missing folders and replaces the file atomically (writeMagOffsetFile); a
// write that fails is reported to the caller, not thrown (the node logs it and goes on). ROS-free.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "pdr_fusion/calibration/mag_offset_file.h"

namespace pdr_fusion {
namespace calibration {

// The store at `path`, or nullopt when the file is not there yet (the store's first use).
// Throws std::runtime_error naming the file and the field for a bad file.
std::optional<MagOffsetFile> readMagOffsetStore(const std::string& path);

class MagOffsetStore {
 public:
  // `interval` [s] of data between writes (> 0; std::invalid_argument otherwise); `writer`
  // names who writes, in the file's comment ("attitude_node /attitude"); the store's runs as
  // they are now (read here; std::runtime_error for a bad file) are what the session adds to.
  MagOffsetStore(std::string path, double interval, std::string writer, std::size_t keep = 3);

  const std::string& path() const { return path_; }
  double interval() const { return interval_; }
  std::optional<MagOffsetFile> read() const { return readMagOffsetStore(path_); }

  // A sample at data time t [s] and the estimate then (nullopt: not known). Writes the estimate
  // once it has been known for `interval` seconds of data since it became known or since the
  // last write (time going back restarts the count). False with *error set when a write failed
  // (the next one is due an interval later); true otherwise.
  bool update(double t, const std::optional<Eigen::Vector3d>& estimate, std::string* error);
  // Writes `offset` now (the end of the run) as the session's run; false with *error set when
  // it cannot.
  bool write(const Eigen::Vector3d& offset, std::string* error);

  std::uint64_t writes() const { return writes_; }  // successful ones

 private:
  std::string path_;
  double interval_;
  std::string writer_;
  std::size_t keep_;
  std::optional<MagOffsetFile> before_;  // the store at the session's start
  bool counting_ = false;                // the estimate known, `since_` set
  double since_ = 0.0;                   // [s] data time the count started at
  bool seen_ = false;                    // a sample given
  double last_t_ = 0.0;                  // [s] the latest sample's
  std::uint64_t writes_ = 0;
};

}  // namespace calibration
}  // namespace pdr_fusion
