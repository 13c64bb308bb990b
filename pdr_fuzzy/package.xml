<?xml version="1.0"?>
<package format="3">
  <name>pdr_fuzzy</name>
  <version>0.1.0</version>
  <description>Step-length estimation of the PDR suite: a Mamdani (max-min, centroid) fuzzy engine,
    rule-base files (own YAML and fuzzylite FLL), baseline models (Weinberg, Kim, constant, height),
    per-walker tuning from walks of known distance, and the step_length_node.</description>
  <maintainer email="pdr@example.org">PDR suite developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>pdr_msgs</depend>
  <depend>roslib</depend>
  <depend>diagnostic_updater</depend>
  <depend>diagnostic_msgs</depend>
  <depend>rosbag</depend>
  <depend>sensor_msgs</depend>
  <depend>pdr_fusion</depend>
  <depend>pdr_driver</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>fuzzylite</test_depend>
  <test_depend>pdr_sim</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
