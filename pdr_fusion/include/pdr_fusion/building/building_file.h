// building.yaml: a building's constants fitted from surveyed walks (pdr_fit_building writes it;
// pdr_offline --building and the live nodes' ~building_file read it). It is here, in the lowest
// package that the attitude and step nodes, step_length_node and the particle filter share, so
// that each of them reads the file itself (building_params.h says which parameters it sets).
// Every error is a BuildingFileError naming the file and the field. ROS-free (std + yaml-cpp).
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
//   mag_hard_iron: walk             # none: the walks' field as recorded; walk: each walk's own
//                                   # hard-iron offset removed first; running: the pipeline's
//                                   # running estimate (absent: none)
// and, for the reader only checked to be numbers: step_scale_p10, step_scale_p90,
// rotation_deviation_median, mag_north_spread, field_walks, scale_walks.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace pdr_fusion {
namespace building {

// The fitted constants (pdr_localization's fitBuilding computes them, see its
// building_constants.h).
struct BuildingConstants {
  std::size_t walks = 0;  // walks the constants come from
  // Start-heading prior: circular mean of the walks' rotations, their circular standard
  // deviation sqrt(-2 ln R) (at most pi) as sigma.
  double heading_offset_mean = 0.0, heading_offset_sigma = 0.0;  // [rad]
  double rotation_deviation_median = 0.0;  // [rad] median |rotation - mean| over the walks
  // The field: circular mean of the field_yaw of the walks with field steps, and their circular
  // standard deviation. NaN when no walk carried the field.
  double mag_north_yaw = 0.0, mag_north_spread = 0.0;  // [rad]
  std::size_t field_walks = 0;
  // Step-length scale: median of the walks' finite scales, and their 10th / 90th percentiles.
  double step_scale = 0.0, step_scale_p10 = 0.0, step_scale_p90 = 0.0;
  std::size_t scale_walks = 0;
};

// How a walk's magnetometer readings are taken (building.yaml's mag_hard_iron, pdr_offline's and
// pdr_fit_building's --mag-hard-iron): none, walk (each walk's own offset, fitted offline over
// the whole recording), running (the pipeline's running estimate, heading/mag_hard_iron).
bool isMagHardIronMode(const std::string& mode);
inline constexpr const char* kMagHardIronModes = "none, walk or running";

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
  // How the walks' magnetometer readings were taken: "none" as recorded, "walk" with each walk's
  // own hard-iron offset (fitted over the whole walk) removed, "running" with the pipeline's
  // running estimate removed. The field's constants suit only runs that read the field the same
  // way.
  std::string mag_hard_iron = "none";
};

// Refuses a repeated or unknown field, a missing one, a value that is not a number or outside its
// range, naming the file, the field and its line.
BuildingFile readBuildingYaml(const std::string& path);
// Throws BuildingFileError naming the file when it cannot be written.
void writeBuildingYaml(const std::string& path, const BuildingFile& building);

}  // namespace building
}  // namespace pdr_fusion
