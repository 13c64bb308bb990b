<?xml version="1.0"?>
<package format="3">
  <name>pdr_fusion</name>
  <version>0.1.0</version>
  <description>Sensor error model and calibration, attitude (second-order complementary filter),
    heading, stationary detection and step detection of the PDR suite.</description>
  <maintainer email="pdr@example.org">PDR suite developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>pdr_msgs</depend>
  <depend>pdr_driver</depend>
  <depend>std_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>rosbag</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libpng-dev</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
