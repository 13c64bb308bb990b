// nodelet_pipeline: a nodelet manager that loads its own nodelets, one process for the whole
// pipeline. `nodelet manager` plus one `nodelet load` process per component would do the same,
// but each loader is an idle roscpp process of its own that costs CPU all the time (measured
// with ./pdr measure-cpu: about 15 us per IMU message each, a third of the suite's total).
//
// ~nodelets (dict, name -> nodelet type, e.g. attitude: pdr_fusion/AttitudeNodelet): loaded in
// the node's namespace under their names (so /ns/attitude reads its parameters from
// /ns/attitude/...); ~num_worker_threads as for nodelet's manager. The manager's services
// (load_nodelet, unload_nodelet, list) stay up, so `nodelet load TYPE <this node>` adds more.
// A nodelet that fails to load (bad parameter, missing map) stops the process with exit code 1,
// as the standalone node would.
#include <nodelet/loader.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <string>
#include <vector>

int main(int argc, char** argv) {
  ros::init(argc, argv, "pdr_manager");
  ros::NodeHandle pnh("~");
  XmlRpc::XmlRpcValue list;
  if (!pnh.getParam("nodelets", list) || list.getType() != XmlRpc::XmlRpcValue::TypeStruct ||
      list.size() == 0) {
    ROS_FATAL("nodelet_pipeline: parameter %s must be a non-empty dict name -> nodelet type",
              pnh.resolveName("nodelets").c_str());
    return 1;
  }
  nodelet::Loader loader(true);
  const nodelet::M_string no_remappings;
  const nodelet::V_string no_argv;
  for (auto& entry : list) {
    if (entry.second.getType() != XmlRpc::XmlRpcValue::TypeString) {
      ROS_FATAL("nodelet_pipeline: %s/%s must be a nodelet type (a string)",
                pnh.resolveName("nodelets").c_str(), entry.first.c_str());
      return 1;
    }
    const std::string name = ros::names::resolve(entry.first);
    const std::string type = static_cast<std::string>(entry.second);
    if (!loader.load(name, type, no_remappings, no_argv)) {
      ROS_FATAL("nodelet_pipeline: nodelet %s (%s) failed to load (its error is above)",
                name.c_str(), type.c_str());
      return 1;
    }
  }
  ROS_INFO("nodelet_pipeline: %d nodelets in one process", list.size());
  ros::spin();
  return 0;
}
