<?xml version="1.0"?>
<package format="3">
  <name>pdr_sim</name>
  <version>0.1.0</version>
  <description>Walk and IMU simulator with ground truth (gait model, routes, the paper's sensor
    error model) and the simulate tool that writes bags; used by tests, benchmarks and the demo.</description>
  <maintainer email="pdr@example.org">PDR suite developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <depend>pdr_msgs</depend>
  <depend>pdr_fusion</depend>
  <depend>pdr_driver</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>diagnostic_msgs</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
</package>
