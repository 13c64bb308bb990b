// A PNG like the paper's Figures 4 and 6: the norm error of each interval (or rotation) before
// (top panel, red) and after calibration (bottom panel, blue), each panel on its own scale with
// labelled ticks. In pdr_fusion_io (libpng); a tiny plotting helper, no plotting library.
#pragma once

#include <string>

#include "pdr_fusion/calibration/accel_calibration.h"

namespace pdr_fusion {
namespace calibration {

// reference > 0: errors in % of it (accelerometer: g, turntable: the rate); reference == 0:
// errors are angles [rad], drawn in degrees (turntable-free gyro). Errors: kBadFile.
Outcome<bool> writeNormErrorPlot(const std::string& path, const TriadCalibration& calibration,
                                 double reference);

}  // namespace calibration
}  // namespace pdr_fusion
