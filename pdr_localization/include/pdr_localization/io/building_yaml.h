// building.yaml: the constants pdr_fit_building fits from surveyed walks and pdr_offline
// --building applies (see building_constants.h and offline/survey_pipeline.h). Every error is a
// BuildingFileError naming the file and the field.
//
//   walks: 12                       # walks the constants come from (>= 2)
//   placement: handheld             # the pipeline the walks were run through
//   step_method: vertical_acceleration
//   step_model: kim
//   step_constant: 0.4725           # the model's constant (kim_k, ...): default x step_scale
//   step_scale: 0.782               # median least-squares track scale of the walks
//   heading_offset_mean: 0.05       # [rad] map yaw - magnetic start heading, circular mean
//   heading_offset_sigma: 0.30      # [rad] their circular standard deviation, (0, pi]
//   mag_north_yaw: 1.62             # [rad] map yaw of the horizontal field (absent: no walk
//   mag_sigma: 0.5                  # [rad]  carried the field; then no mag_sigma either)
// and, for the reader only checked to be numbers: step_scale_p10, step_scale_p90,
// rotation_deviation_median, mag_north_spread, field_walks, scale_walks.
#pragma once

#include <stdexcept>
#include <string>

#include "pdr_localization/building_constants.h"

namespace pdr_localization {
namespace io {

class BuildingFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BuildingFile {
  BuildingConstants constants;
  std::string placement;    // waist | handheld
  std::string step_method;  // pdr_fusion's method name
  std::string step_model;   // kim | weinberg | constant | height
  double step_constant = 0.0;
  bool has_field = false;  // mag_north_yaw and mag_sigma given
  double mag_sigma = 0.5;  // [rad] per-step sigma of the field observation
};

// Refuses a repeated or unknown field, a missing one, a value that is not a number or outside its
// range, naming the file, the field and its line.
BuildingFile readBuildingYaml(const std::string& path);
// Throws BuildingFileError naming the file when it cannot be written.
void writeBuildingYaml(const std::string& path, const BuildingFile& building);

}  // namespace io
}  // namespace pdr_localization
