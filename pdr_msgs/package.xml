<?xml version="1.0"?>
<package format="3">
  <name>pdr_msgs</name>
  <version>0.1.0</version>
  <description>Messages of the PDR suite: detected steps and steps with their length.</description>
  <maintainer email="pdr@example.org">PDR suite developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
