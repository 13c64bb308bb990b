<?xml version="1.0"?>
<package format="3">
  <name>pdr_driver</name>
  <version>0.1.0</version>
  <description>IMU driver of the PDR suite: transports (tty incl. rfcomm, RFCOMM socket, TCP),
    byte-stream parsers (WitMotion, the project's pdr protocol, csv), device-to-host time mapping,
    the imu_driver node with reconnect and diagnostics, and recording importers.</description>
  <maintainer email="pdr@example.org">PDR suite developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>diagnostic_msgs</depend>
  <depend>rosbag</depend>
  <depend>pdr_msgs</depend>
  <depend>eigen</depend>
  <depend>libbluetooth-dev</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
