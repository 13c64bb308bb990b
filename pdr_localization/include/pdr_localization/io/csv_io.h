// CSV inputs of the evaluation harness. Columns are found by their header names; errors name the
// file, the line and the column.
#pragma once

#include <string>
#include <vector>

#include "pdr_localization/motion_model.h"
#include "pdr_localization/run_pooling.h"
#include "pdr_localization/trace_evaluation.h"

namespace pdr_localization {
namespace io {

// Step events: required columns t [s], length [m], heading [rad, ENU yaw]; optional
// length_variance [m^2], heading_variance [rad^2] (0 when absent). Rows sorted by t.
std::vector<StepInput> readStepCsv(const std::string& path);
// Surveyed waypoints: columns t [s], x [m], y [m].
std::vector<Waypoint> readWaypointCsv(const std::string& path);
// A pdr_offline run's errors.csv (its columns by name: t, scored, error, oracle_error, optional
// smoothed_error; NaN written "nan"): per estimate the errors at the scored rows (scored 1), the
// rows and those not scored counted; `name` is `path`. An estimate NaN at every scored row (the
// oracle without headings) is absent. Throws MapError naming the file, the line and the column:
// scored neither 0 nor 1, a negative error, the filter's error NaN in a scored row, an estimate
// NaN in some scored rows only, and what readStepCsv refuses (a missing column, a value that is
// not a number, t going backwards).
WalkErrors readErrorsCsv(const std::string& path);
// The traces of a recorded data set: the names of the files in `folder` that end in `suffix`
// (e.g. ".waypoints.csv"), the suffix removed, sorted. Throws MapError naming the folder when it
// cannot be read.
std::vector<std::string> listTraceIds(const std::string& folder, const std::string& suffix);

}  // namespace io
}  // namespace pdr_localization
