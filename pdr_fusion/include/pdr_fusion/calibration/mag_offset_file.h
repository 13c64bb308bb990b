// A magnetometer's hard-iron offset known beforehand (a phone's, fitted on an earlier walk), kept
// in a file across runs: the fusion nodes' own parameter, so the file loads onto them as it is
// (launch mag_offset_file:=FILE, or rosparam load FILE /attitude), and pdr_offline reads it back
// (--mag-offset-file):
//   heading:
//     mag_offset: [x, y, z]   # device frame [T]
// pdr_offline --mag-offset-out writes it (the walk's own fit, or the running estimate at the
// end). Nothing else may be in the file: a node would take any other parameter, pdr_offline would
// not. ROS-free.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>

namespace pdr_fusion {
namespace calibration {

// A component beyond this [T] is not a hard-iron offset (magnetometers saturate at a few mT): a
// file written in uT, most likely.
constexpr double kMaxMagOffset = 1e-2;

// Throws std::runtime_error naming the file when it cannot be written (its folder must exist).
// `source` goes into the file's comment (how the offset was found). Atomic: written to a
// temporary file beside it (PATH.tmpPID) and renamed over it, so a reader never sees half a
// file; on an error the file is as it was.
void writeMagOffsetFile(const std::string& path, const Eigen::Vector3d& offset,
                        const std::string& source);
// Throws std::runtime_error naming the file, and the field and line at fault.
Eigen::Vector3d readMagOffsetFile(const std::string& path);

}  // namespace calibration
}  // namespace pdr_fusion
