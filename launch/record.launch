<launch>
  <!-- Headless recording on the walker's small computer: the driver and, unless pipeline:=false,
       the whole pipeline, everything into one bag to replay and view in rviz later
       (replay.launch). roslaunch launch/record.launch port:=/dev/rfcomm0 bag:=walk.bag -->
  <arg name="bag"/>
  <arg name="port" default="/dev/rfcomm0"/>
  <arg name="protocol" default="witmotion"/>
  <arg name="witmotion_rate" default="0"/>   <!-- [Hz] written to a WitMotion module (pipeline.launch) -->
  <arg name="witmotion_save" default="false"/>
  <arg name="expected_rate" default=""/>     <!-- [Hz] for diagnostics; empty: witmotion_rate or 100 -->
  <arg name="placement" default="waist"/>
  <arg name="walker_height" default="1.75"/>
  <arg name="pipeline" default="true"/>
  <arg name="map" default="$(dirname)/../maps/exhibition_hall.yaml"/>
  <arg name="initial_mode" default="wait"/>
  <arg name="initial_x" default="0.0"/>
  <arg name="initial_y" default="0.0"/>
  <arg name="initial_yaw" default="0.0"/>

  <!-- Live, on wall time: also on a master where replay.launch left /use_sim_time true
       (the nodes would wait for a /clock that never comes). -->
  <param name="/use_sim_time" value="false"/>
  <include file="$(dirname)/pipeline.launch" if="$(arg pipeline)">
    <arg name="port" value="$(arg port)"/>
    <arg name="protocol" value="$(arg protocol)"/>
    <arg name="witmotion_rate" value="$(arg witmotion_rate)"/>
    <arg name="witmotion_save" value="$(arg witmotion_save)"/>
    <arg name="expected_rate" value="$(arg expected_rate)"/>
    <arg name="placement" value="$(arg placement)"/>
    <arg name="walker_height" value="$(arg walker_height)"/>
    <arg name="map" value="$(arg map)"/>
    <arg name="initial_mode" value="$(arg initial_mode)"/>
    <arg name="initial_x" value="$(arg initial_x)"/>
    <arg name="initial_y" value="$(arg initial_y)"/>
    <arg name="initial_yaw" value="$(arg initial_yaw)"/>
  </include>
  <node pkg="pdr_driver" type="imu_driver" name="imu_driver" respawn="true"
        unless="$(arg pipeline)">
    <param name="port" value="$(arg port)"/>
    <param name="protocol" value="$(arg protocol)"/>
    <param name="witmotion_rate" value="$(arg witmotion_rate)"/>
    <param name="witmotion_save" value="$(arg witmotion_save)"/>
    <param name="expected_rate" value="$(arg expected_rate)" unless="$(eval expected_rate == '')"/>
  </node>
  <node pkg="rosbag" type="record" name="record"
        args="-O $(arg bag) imu/data_raw imu/mag imu/pressure floor imu/data imu/heading imu/calibration pdr/step_events pdr/steps pdr/forward_velocity pdr/moving_index pdr/odom pdr/pose pdr/path pdr/smoothed_path particlecloud tf tf_static map diagnostics"/>
</launch>
