#include "pdr_fusion/building/building_params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace pdr_fusion {
namespace building {
namespace {

BuildingParam make(Component c, const std::string& name, const std::string& field) {
  BuildingParam p;
  p.component = c;
  p.name = name;
  p.field = field;
  return p;
}
BuildingParam flag(Component c, const std::string& name, const std::string& field, bool v) {
  BuildingParam p = make(c, name, field);
  p.type = BuildingParam::Type::Bool;
  p.flag = v;
  return p;
}
BuildingParam number(Component c, const std::string& name, const std::string& field, double v) {
  BuildingParam p = make(c, name, field);
  p.type = BuildingParam::Type::Number;
  p.number = v;
  return p;
}
BuildingParam text(Component c, const std::string& name, const std::string& field,
                   const std::string& v) {
  BuildingParam p = make(c, name, field);
  p.type = BuildingParam::Type::Text;
  p.text = v;
  return p;
}

// The step model's parameter holding its constant (the reader allows these four models).
std::string constantParam(const std::string& model) {
  if (model == "kim") return "kim_k";
  if (model == "weinberg") return "weinberg_k";
  if (model == "constant") return "constant_length";
  return "walker_height";  // height
}

}  // namespace

std::string BuildingParam::valueText() const {
  if (type == Type::Bool) return flag ? "true" : "false";
  if (type == Type::Text) return text;
  // The shortest of 15 or 17 digits that reads back as the same number.
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", number);
  if (std::strtod(buf, nullptr) != number) std::snprintf(buf, sizeof buf, "%.17g", number);
  return buf;
}

std::vector<BuildingParam> buildingParams(const BuildingFile& b) {
  const Component F = Component::Fusion, S = Component::StepLength, P = Component::ParticleFilter;
  const std::string start = "magnetic start heading (its constants are fitted with it)";
  std::vector<BuildingParam> params = {
      text(F, "placement", "placement", b.placement),
      text(F, "steps/method", "step_method", b.step_method),
      flag(F, "heading/use_magnetometer", start, true),
      flag(F, "heading/mag_initial_yaw", start, true),
      number(F, "heading/mag_gain", start, 0.0),
      text(F, "heading/mag_hard_iron", "mag_hard_iron", b.mag_hard_iron),
      text(S, "model", "step_model", b.step_model),
      number(S, constantParam(b.step_model), "step_constant", b.step_constant)};
  if (b.step_model != "height")
    params.push_back(
        number(S, "walker_height", "step_constant (fitted for no walker height)", 0.0));
  const BuildingConstants& c = b.constants;
  params.push_back(flag(P, "heading_offset_prior", "heading_offset_mean and _sigma", true));
  params.push_back(number(P, "heading_offset_mean", "heading_offset_mean", c.heading_offset_mean));
  params.push_back(
      number(P, "heading_offset_sigma", "heading_offset_sigma", c.heading_offset_sigma));
  if (b.has_field) {
    params.push_back(flag(P, "mag_observation", "mag_north_yaw and mag_sigma", true));
    params.push_back(number(P, "mag_north_yaw", "mag_north_yaw", c.mag_north_yaw));
    params.push_back(number(P, "mag_sigma", "mag_sigma", b.mag_sigma));
  }
  return params;
}

std::vector<BuildingParam> buildingParams(const BuildingFile& file, Component component) {
  std::vector<BuildingParam> all = buildingParams(file), mine;
  std::copy_if(all.begin(), all.end(), std::back_inserter(mine),
               [&](const BuildingParam& p) { return p.component == component; });
  return mine;
}

bool agrees(const BuildingParam& p, bool value) {
  return p.type == BuildingParam::Type::Bool && p.flag == value;
}

bool agrees(const BuildingParam& p, double value) {
  return p.type == BuildingParam::Type::Number &&
         std::abs(value - p.number) <= 1e-9 * std::max(1.0, std::abs(p.number));
}

bool agrees(const BuildingParam& p, const std::string& value) {
  return p.type == BuildingParam::Type::Text && p.text == value;
}

std::string conflictMessage(const BuildingParam& p, const std::string& resolved_name,
                            const std::string& value, const std::string& path) {
  return "parameter " + resolved_name + " = " + value + " conflicts with building file " + path +
         ", whose " + p.field + " sets it to " + p.valueText() +
         " (leave the parameter out, or give it the file's value)";
}

}  // namespace building
}  // namespace pdr_fusion
