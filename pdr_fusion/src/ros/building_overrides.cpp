#include "pdr_fusion/ros/building_overrides.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "pdr_driver/ros/params.h"

namespace pdr_fusion {
namespace ros_layer {
namespace {

using building::BuildingParam;
using pdr_driver::ParamError;
using XmlRpc::XmlRpcValue;

const std::string kMirror = "building_applied";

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

// The mirror's leaves by parameter name (the server nests "heading/mag_gain" as dicts).
void leaves(XmlRpcValue& v, const std::string& name, std::map<std::string, XmlRpcValue>& out) {
  if (v.getType() != XmlRpcValue::TypeStruct) {
    out[name] = v;
    return;
  }
  for (auto& entry : v)
    leaves(entry.second, name.empty() ? entry.first : name + "/" + entry.first, out);
}

// The parameters that still hold what an earlier start of the node wrote (~building_applied).
std::map<std::string, XmlRpcValue> standing(const ros::NodeHandle& pnh) {
  std::map<std::string, XmlRpcValue> written, still;
  XmlRpcValue mirror;
  if (!pnh.getParam(kMirror, mirror)) return still;
  if (mirror.getType() != XmlRpcValue::TypeStruct) {
    throw ParamError("parameter " + pnh.resolveName(kMirror) +
                     " is not a dict (the node writes it: leave it to the node)");
  }
  leaves(mirror, "", written);
  for (const auto& [name, value] : written) {
    XmlRpcValue now;
    if (pnh.getParam(name, now) && now == value) still[name] = value;
  }
  return still;
}

// A value as the messages show it: words quoted, numbers as a launch file would write them.
std::string shown(XmlRpcValue v) {
  switch (v.getType()) {
    case XmlRpcValue::TypeBoolean:
      return static_cast<bool>(v) ? "true" : "false";
    case XmlRpcValue::TypeString:
      return "'" + static_cast<std::string>(v) + "'";
    case XmlRpcValue::TypeDouble: {
      BuildingParam p;
      p.number = static_cast<double>(v);
      return p.valueText();
    }
    case XmlRpcValue::TypeInt:
      return std::to_string(static_cast<int>(v));
    default:
      return v.toXml();
  }
}

// Stops the node on what an earlier start took from a file and the file (or none) does not set
// now: it cannot be told from a value given again by hand or by a launch file.
void refuseLeftOver(const ros::NodeHandle& pnh, const std::map<std::string, XmlRpcValue>& own,
                    const std::vector<BuildingParam>& params, const std::string& path) {
  std::string left;
  int count = 0;
  for (const auto& [name, value] : own) {
    // A structured binding cannot be captured before C++20: the name through a reference.
    const auto set = [&key = name](const BuildingParam& p) { return p.name == key; };
    if (std::any_of(params.begin(), params.end(), set)) continue;
    left += (count++ ? ", " : "") + pnh.resolveName(name) + " = " + shown(value);
  }
  if (count == 0) return;
  const std::string it = count > 1 ? "them" : "it";
  throw ParamError(
      (count > 1 ? "parameters " : "parameter ") + left + (count > 1 ? " are" : " is") +
      " what this node took from a building file on an earlier start (" + pnh.resolveName(kMirror) +
      "), and " +
      (path.empty() ? "no building file sets " : "building file " + path + " does not set ") + it +
      " now: delete " + it + ", or start the master anew");
}

}  // namespace

BuildingOverrides::BuildingOverrides(const ros::NodeHandle& pnh, building::Component component,
                                     const std::vector<Reconciled>& reconciled)
    : pnh_(pnh) {
  std::string path;
  if (pnh.hasParam("building_file")) {
    const std::string name = "parameter " + pnh.resolveName("building_file");
    path = pdr_driver::param<std::string>(pnh, "building_file", "");
    if (path.empty()) throw ParamError(name + " is empty (leave it out for no building file)");
    building::BuildingFile file;
    try {
      file = building::readBuildingYaml(path);
    } catch (const building::BuildingFileError& e) {
      throw ParamError(name + ": " + e.what());
    }
    params_ = building::buildingParams(file, component);
  }
  // What an earlier start took from a file: the file's value replaces it where the file sets it.
  const std::map<std::string, XmlRpcValue> own = standing(pnh);
  refuseLeftOver(pnh, own, params_, path);
  for (const BuildingParam& p : params_) {
    if (own.count(p.name) || !pnh.hasParam(p.name)) {
      taken_.insert(p.name);
      continue;
    }
    const std::string value = contradiction(pnh, p);
    const bool kept = std::any_of(reconciled.begin(), reconciled.end(), [&](const Reconciled& r) {
      return r.name == p.name && p.type == BuildingParam::Type::Text && r.file == p.text &&
             "'" + r.given + "'" == value;
    });
    if (kept) {
      kept_.insert(p.name);
      continue;
    }
    if (!value.empty()) throw ParamError(conflictMessage(p, pnh.resolveName(p.name), value, path));
  }
  if (pnh.hasParam(kMirror)) pnh.deleteParam(kMirror);  // rewritten by what apply() takes
  path_ = path;
}

void BuildingOverrides::show(const std::string& name, const XmlRpcValue& value) {
  if (!taken_.count(name)) return;  // given explicitly, and agreeing: the server shows it
  pnh_.setParam(name, value);
  pnh_.setParam(kMirror + "/" + name, value);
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
  if (const BuildingParam* p = find(name, BuildingParam::Type::Bool)) {
    value = p->flag;
    show(name, XmlRpcValue(value));
  }
}

void BuildingOverrides::apply(const std::string& name, double& value) {
  if (const BuildingParam* p = find(name, BuildingParam::Type::Number)) {
    value = p->number;
    show(name, XmlRpcValue(value));
  }
}

void BuildingOverrides::apply(const std::string& name, std::string& value) {
  if (const BuildingParam* p = find(name, BuildingParam::Type::Text)) {
    if (kept_.count(name)) return;  // the explicit value, reconciled with the file's
    value = p->text;
    show(name, XmlRpcValue(value));
  }
}

void BuildingOverrides::checkAllApplied() const {
  for (const BuildingParam& p : params_) {
    if (!applied_.count(p.name))
      throw std::logic_error("building parameter " + p.name + " is not read by this node");
  }
}

}  // namespace ros_layer
}  // namespace pdr_fusion
