<?xml version="1.0"?>
<package format="3">
  <name>pdr_localization</name>
  <version>0.1.0</version>
  <description>Occupancy maps (map_server YAML with PGM/PNG, OctoMap floor slices, floor-plan
    images), the map loader node, dead reckoning from steps and the map-constrained particle
    filter node of the PDR suite, and the offline runner (the whole pipeline on a recording).</description>
  <maintainer email="pdr@example.org">PDR suite developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>diagnostic_updater</depend>
  <depend>diagnostic_msgs</depend>
  <depend>pdr_msgs</depend>
  <depend>rosbag</depend>
  <depend>roslib</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2_msgs</depend>
  <depend>pdr_fusion</depend>
  <depend>pdr_fuzzy</depend>
  <depend>pdr_driver</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>octomap</depend>
  <depend>libpng-dev</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>pdr_sim</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
