<?xml version="1.0"?>
<package format="3">
  <name>pdr_launch</name>
  <version>0.1.0</version>
  <description>System launch files of the PDR suite (live module, demo on the emulator, headless
    recording, replay), the rviz configuration, the mounting transform node and the system tests
    (headless rviz, end to end).</description>
  <maintainer email="pdr@example.org">PDR suite developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>eigen</depend>
  <depend>rosbag</depend>
  <depend>pdr_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>pdr_sim</depend>
  <depend>pdr_localization</depend>
  <depend>pdr_driver</depend>
  <depend>nodelet</depend>
  <depend>pdr_fusion</depend>
  <depend>pdr_fuzzy</depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <build_depend>roslaunch</build_depend>
</package>
