// A magnetometer's hard-iron offset known beforehand (a phone's, fitted on earlier walks), kept
// in a file across runs: the fusion nodes' own parameter, so the file loads onto them as it is
// (launch mag_offset_file:=FILE, or rosparam load FILE /attitude), and pdr_offline reads it back
// (--mag-offset-file):
//   heading:
//     mag_offset: [x, y, z]      # device frame [T]: the median of the runs below
//   mag_offset_runs:             # optional: the last runs' own offsets [T], oldest first
//     - [x, y, z]
// A store (pdr_offline --mag-offset-out) adds each run's offset to the runs, keeps the last few
// and writes their component-wise median as the offset: one poor fit (a short walk, a walk
// near steel) does not become the next run's start. Nothing else may be in the file: a node
// would take any other parameter, pdr_offline would not. ROS-free.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace pdr_fusion {
namespace calibration {

// A component beyond this [T] is not a hard-iron offset (magnetometers saturate at a few mT): a
// file written in uT, most likely.
constexpr double kMaxMagOffset = 1e-2;

struct MagOffsetFile {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // heading.mag_offset
  std::vector<Eigen::Vector3d> runs;                 // mag_offset_runs (empty when absent)
};

// The component-wise median of `runs` (the mean of the middle two for an even count). Needs at
// least one.
Eigen::Vector3d medianOffset(const std::vector<Eigen::Vector3d>& runs);

// `store`'s runs (or, without any, its offset as the one earlier run; no store: none) with `run`
// added, the last `keep` (>= 1) of them kept, and their median as the offset.
MagOffsetFile addRun(const std::optional<MagOffsetFile>& store, const Eigen::Vector3d& run,
                     std::size_t keep);

// Throws std::runtime_error naming the file when it cannot be written (its folder must exist).
// `source` goes into the file's comment (how the offset was found). Atomic: written to a
// temporary file beside it (PATH.tmpPID) and renamed over it, so a reader never sees half a
// file; on an error the file is as it was.
void writeMagOffsetFile(const std::string& path, const MagOffsetFile& file,
                        const std::string& source);
// Throws std::runtime_error naming the file, and the field and line at fault.
MagOffsetFile readMagOffsetFile(const std::string& path);

}  // namespace calibration
}  // namespace pdr_fusion
