#include "pdr_fusion/ros/building_overrides.h"

#include <stdexcept>

#include "pdr_driver/ros/params.h"

namespace pdr_fusion {
namespace ros_layer {
namespace {

using building::BuildingParam;
using pdr_driver::ParamError;

// The explicit value of `p`'s parameter when it is set and says otherwise (as text), else "".
std::string contradiction(const ros::NodeHandle& pnh, const BuildingParam& p) {
  switch (p.type) {
    case BuildingParam::Type::Bool: {
      const bool v = pdr_driver::param(pnh, p.name, p.flag);
      return agrees(p, v) ? "" : (v ? "true" : "false");
    }
    case BuildingParam::Type::Number: {
      const double v = pdr_driver::param(pnh, p.name, p.number);
      if (agrees(p, v)) return "";
      BuildingParam shown = p;
      shown.number = v;
      return shown.valueText();
    }
    case BuildingParam::Type::Text: {
      const std::string v = pdr_driver::param(pnh, p.name, p.text);
      return agrees(p, v) ? "" : "'" + v + "'";
    }
  }
  return "";
}

}  // namespace

BuildingOverrides::BuildingOverrides(const ros::NodeHandle& pnh, building::Component component) {
  if (!pnh.hasParam("building_file")) return;
  const std::string name = "parameter " + pnh.resolveName("building_file");
  const std::string path = pdr_driver::param<std::string>(pnh, "building_file", "");
  if (path.empty()) throw ParamError(name + " is empty (leave it out for no building file)");
  building::BuildingFile file;
  try {
    file = building::readBuildingYaml(path);
  } catch (const building::BuildingFileError& e) {
    throw ParamError(name + ": " + e.what());
  }
  params_ = building::buildingParams(file, component);
  for (const BuildingParam& p : params_) {
    if (!pnh.hasParam(p.name)) continue;
    const std::string value = contradiction(pnh, p);
    if (!value.empty()) throw ParamError(conflictMessage(p, pnh.resolveName(p.name), value, path));
  }
  path_ = path;
}

const BuildingParam* BuildingOverrides::find(const std::string& name, BuildingParam::Type t) {
  for (const BuildingParam& p : params_) {
    if (p.name != name) continue;
    if (p.type != t) throw std::logic_error("building parameter " + name + " read as another type");
    applied_.insert(name);
    return &p;
  }
  return nullptr;
}

void BuildingOverrides::apply(const std::string& name, bool& value) {
  if (const BuildingParam* p = find(name, BuildingParam::Type::Bool)) value = p->flag;
}

void BuildingOverrides::apply(const std::string& name, double& value) {
  if (const BuildingParam* p = find(name, BuildingParam::Type::Number)) value = p->number;
}

void BuildingOverrides::apply(const std::string& name, std::string& value) {
  if (const BuildingParam* p = find(name, BuildingParam::Type::Text)) value = p->text;
}

void BuildingOverrides::checkAllApplied() const {
  for (const BuildingParam& p : params_) {
    if (!applied_.count(p.name))
      throw std::logic_error("building parameter " + p.name + " is not read by this node");
  }
}

}  // namespace ros_layer
}  // namespace pdr_fusion
