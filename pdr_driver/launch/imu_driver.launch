<launch>
  <!-- The IMU driver alone. Examples:
       roslaunch pdr_driver imu_driver.launch port:=rfcomm://AA:BB:CC:DD:EE:FF/1
       roslaunch pdr_driver imu_driver.launch port:=/dev/ttyUSB0 protocol:=pdr expected_rate:=200
       roslaunch pdr_driver imu_driver.launch port:=/dev/rfcomm0 witmotion_rate:=100
       expected_rate empty: the node's default (100 Hz, or witmotion_rate when that is set). -->
  <arg name="port" default="/dev/rfcomm0"/>
  <arg name="protocol" default="witmotion"/>
  <arg name="frame_id" default="imu_link"/>
  <arg name="expected_rate" default=""/>
  <arg name="witmotion_rate" default="0"/>
  <arg name="witmotion_save" default="false"/>
  <arg name="accel_range_g" default="16"/>
  <arg name="gyro_range_dps" default="2000"/>
  <node pkg="pdr_driver" type="imu_driver" name="imu_driver" output="screen">
    <param name="port" value="$(arg port)"/>
    <param name="protocol" value="$(arg protocol)"/>
    <param name="frame_id" value="$(arg frame_id)"/>
    <param if="$(eval arg('expected_rate') != '')" name="expected_rate"
           value="$(arg expected_rate)"/>
    <param name="witmotion_rate" value="$(arg witmotion_rate)"/>
    <param name="witmotion_save" value="$(arg witmotion_save)"/>
    <param name="accel_range_g" value="$(arg accel_range_g)"/>
    <param name="gyro_range_dps" value="$(arg gyro_range_dps)"/>
  </node>
</launch>
