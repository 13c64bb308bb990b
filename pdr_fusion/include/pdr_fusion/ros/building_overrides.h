// ~building_file on a node: pdr_fit_building's building.yaml, read by the node itself, its
// parameters for the node's component (pdr_fusion/building/building_params.h) taking the place of
// the node's own. Shared by the attitude and step nodes (param_loader), step_length_node and the
// particle filter. Worded as every node's parameter errors (pdr_driver/ros/params.h):
//   - a bad file: ParamError "parameter /attitude/building_file: F: field 'step_model' ...";
//   - a parameter set explicitly that says otherwise: ParamError "parameter
//     /attitude/placement = handheld conflicts with building file F, whose placement sets it to
//     waist (...)"; one that agrees is accepted.
// The node then stops (exits 1; a nodelet's load fails).
// What the node takes from the file and was not given explicitly it writes onto its private
// parameters (rosparam get /attitude/placement shows what the node uses), and mirrors under
// ~building_applied (rosparam dump shows which values came from the file). On a later start on the
// same master a parameter that still holds its mirrored value is the node's own: replaced by the
// file's when the file sets it; otherwise (another file, or none) the node stops naming it, as it
// cannot tell it from a value given again by hand or by a launch file ("parameter
// /attitude/heading/mag_gain = 0 is what this node took from a building file on an earlier start
// (/attitude/building_applied), and no building file sets it now: delete it, or start the master
// anew"). One set to another value since is explicit as any other.
#pragma once

#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <set>
#include <string>
#include <vector>

#include "pdr_fusion/building/building_params.h"

namespace pdr_fusion {
namespace ros_layer {

// An explicit value the file's does not replace: `given` where the file says `file`, taken as
// consistent with it (the fusion nodes: mag_hard_iron running against a file fitted walk when
// the offset is known beforehand, param_loader).
struct Reconciled {
  std::string name, given, file;
};

class BuildingOverrides {
 public:
  // Without ~building_file: overrides nothing.
  BuildingOverrides(const ros::NodeHandle& pnh, building::Component component,
                    const std::vector<Reconciled>& reconciled = {});

  bool active() const { return !path_.empty(); }
  const std::string& path() const { return path_; }

  // `value` becomes the file's when it sets parameter `name`, and the server shows it (throws
  // std::logic_error when the file's parameter has another type: a loader reading it wrongly).
  void apply(const std::string& name, bool& value);
  void apply(const std::string& name, double& value);
  void apply(const std::string& name, std::string& value);
  // Throws std::logic_error naming a parameter of the file that no apply() took: the node's
  // loader does not read it, and the file would be half applied.
  void checkAllApplied() const;

 private:
  const building::BuildingParam* find(const std::string& name, building::BuildingParam::Type t);
  // ~name and its mirror become `value` when the node took it (not given explicitly).
  void show(const std::string& name, const XmlRpc::XmlRpcValue& value);
  ros::NodeHandle pnh_;
  std::string path_;
  std::vector<building::BuildingParam> params_;
  std::set<std::string> applied_;
  std::set<std::string> taken_;  // the file's parameters not given explicitly
  std::set<std::string> kept_;   // given explicitly, another value reconciled with the file's
};

}  // namespace ros_layer
}  // namespace pdr_fusion
