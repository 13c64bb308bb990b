// CSV inputs of the evaluation harness. Columns are found by their header names; errors name the
// file, the line and the column.
#pragma once

#include <string>
#include <vector>

#include "pdr_localization/motion_model.h"
#include "pdr_localization/trace_evaluation.h"

namespace pdr_localization {
namespace io {

// Step events: required columns t [s], length [m], heading [rad, ENU yaw]; optional
// length_variance [m^2], heading_variance [rad^2] (0 when absent). Rows sorted by t.
std::vector<StepInput> readStepCsv(const std::string& path);
// Surveyed waypoints: columns t [s], x [m], y [m].
std::vector<Waypoint> readWaypointCsv(const std::string& path);
// The traces of a recorded data set: the names of the files in `folder` that end in `suffix`
// (e.g. ".waypoints.csv"), the suffix removed, sorted. Throws MapError naming the folder when it
// cannot be read.
std::vector<std::string> listTraceIds(const std::string& folder, const std::string& suffix);

}  // namespace io
}  // namespace pdr_localization
