#include "pdr_fusion/calibration/mag_offset_store.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "pdr_driver/output_folder.h"
#include "pdr_fusion/calibration/mag_offset_file.h"

namespace pdr_fusion {
namespace calibration {

std::optional<MagOffsetFile> readMagOffsetStore(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  return readMagOffsetFile(path);
}

MagOffsetStore::MagOffsetStore(std::string path, double interval, std::string writer,
                               std::size_t keep)
    : path_(std::move(path)), interval_(interval), writer_(std::move(writer)), keep_(keep) {
  if (!(interval_ > 0.0 && std::isfinite(interval_)))
    throw std::invalid_argument("MagOffsetStore: interval must be > 0");
  if (keep_ < 1) throw std::invalid_argument("MagOffsetStore: keep must be >= 1");
  before_ = readMagOffsetStore(path_);
}

bool MagOffsetStore::update(double t, const std::optional<Eigen::Vector3d>& estimate,
                            std::string* error) {
  if (!std::isfinite(t)) return true;
  const bool back = seen_ && t < last_t_;
  last_t_ = t;
  seen_ = true;
  if (!estimate) {
    counting_ = false;
    return true;
  }
  if (!counting_ || back) {
    counting_ = true;
    since_ = t;
    return true;
  }
  if (t - since_ < interval_) return true;
  since_ = t;
  return write(*estimate, error);
}

bool MagOffsetStore::write(const Eigen::Vector3d& offset, std::string* error) {
  char source[160];
  if (seen_) {
    std::snprintf(source, sizeof source, "the running estimate of %s at the sample stamped %.1f s",
                  writer_.c_str(), last_t_);
  } else {
    std::snprintf(source, sizeof source, "the running estimate of %s before any sample",
                  writer_.c_str());
  }
  try {
    pdr_driver::createParentFolder(path_);
    const MagOffsetFile file = addRun(before_, offset, keep_);
    writeMagOffsetFile(path_, file,
                       "the median of the store's last " + std::to_string(file.runs.size()) +
                           " runs (the last: " + source + ")");
  } catch (const std::runtime_error& e) {
    *error = e.what();
    return false;
  }
  ++writes_;
  return true;
}

}  // namespace calibration
}  // namespace pdr_fusion
