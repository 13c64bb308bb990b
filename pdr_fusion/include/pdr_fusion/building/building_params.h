// What building.yaml sets, as the nodes' private parameters: the one mapping of the file onto the
// suite's settings. The live nodes apply it to their parameters (ros/building_overrides.h);
// pdr_offline --building to its options. ROS-free.
//   fusion (attitude and step nodes): placement, steps/method, and the magnetic start heading:
//     heading/use_magnetometer true, heading/mag_initial_yaw true, heading/mag_gain 0 (the
//     constants are fitted with the steps' headings magnetic and no pull along the walk),
//     heading/mag_hard_iron (mag_hard_iron: how the walks' field was read);
//   step_length: model, and its constant in the model's parameter (kim_k, weinberg_k,
//     constant_length; height: walker_height); for the other models walker_height 0 (the
//     constant is fitted at the reference height, a walker height would scale it again);
//   particle_filter: heading_offset_prior true, heading_offset_mean, heading_offset_sigma, and
//     when the file has the field mag_observation true, mag_north_yaw, mag_sigma.
#pragma once

#include <string>
#include <vector>

#include "pdr_fusion/building/building_file.h"

namespace pdr_fusion {
namespace building {

enum class Component { Fusion, StepLength, ParticleFilter };

struct BuildingParam {
  enum class Type { Bool, Number, Text };
  Component component = Component::Fusion;
  std::string name;   // the node's private parameter ("heading/mag_gain")
  std::string field;  // what in the file sets it ("step_constant")
  Type type = Type::Number;
  bool flag = false;
  double number = 0.0;
  std::string text;
  // The value as a launch file would write it: "true", "0.4725" (17 digits when needed), "kim".
  std::string valueText() const;
};

// Every parameter the file sets, in the order above.
std::vector<BuildingParam> buildingParams(const BuildingFile& file);
// Those of one component.
std::vector<BuildingParam> buildingParams(const BuildingFile& file, Component component);

// Whether an explicitly set value says the same as the file: the same flag or word, or a number
// within 1e-9 relative (a value typed with fewer digits than the file's 17 still agrees).
bool agrees(const BuildingParam& p, bool value);
bool agrees(const BuildingParam& p, double value);
bool agrees(const BuildingParam& p, const std::string& value);

// "parameter /attitude/placement = handheld conflicts with building file F, whose placement
// sets it to waist (...)": the parameter as resolved, its value, the file and the file's value.
std::string conflictMessage(const BuildingParam& p, const std::string& resolved_name,
                            const std::string& value, const std::string& path);

}  // namespace building
}  // namespace pdr_fusion
