<launch>
  <!-- Two machines of one ROS graph: the driver on the walker's small computer (next to the
       Bluetooth module), the rest of the pipeline on this machine. Start it here with
         ROS_MASTER_URI=http://<this machine>:11311 ROS_IP=<this machine's address>
         ./pdr launch split.launch walker:=<walker address> walker_user:=<login>
       roslaunch starts the driver over ssh (the walker needs this checkout, built, at the same
       path, and the host key in ~/.ssh/known_hosts); the walker sets its own ROS_IP through
       walker_ip. See README, "Several walkers, several machines". -->
  <arg name="walker"/>                                <!-- the walker computer's address -->
  <arg name="walker_user" default="$(optenv USER)"/>
  <arg name="walker_ip" default="$(arg walker)"/>     <!-- ROS_IP the walker advertises -->
  <arg name="env_loader" default="$(dirname)/../scripts/env_loader.sh"/>
  <arg name="port" default="/dev/rfcomm0"/>
  <arg name="protocol" default="witmotion"/>
  <arg name="witmotion_rate" default="0"/>            <!-- [Hz] as in pipeline.launch -->
  <arg name="witmotion_save" default="false"/>
  <arg name="expected_rate" default=""/>
  <arg name="placement" default="waist"/>
  <arg name="calibration" default=""/>
  <arg name="walker_height" default="1.75"/>
  <arg name="map" default="$(dirname)/../maps/exhibition_hall.yaml"/>
  <arg name="initial_mode" default="wait"/>

  <!-- Live, on wall time: also on a master where replay.launch left /use_sim_time true
       (the nodes would wait for a /clock that never comes). -->
  <param name="/use_sim_time" value="false"/>
  <machine name="walker" address="$(arg walker)" user="$(arg walker_user)"
           env-loader="$(arg env_loader)" timeout="20"/>
  <node machine="walker" pkg="pdr_driver" type="imu_driver" name="imu_driver" respawn="true">
    <env name="ROS_IP" value="$(arg walker_ip)"/>
    <param name="port" value="$(arg port)"/>
    <param name="protocol" value="$(arg protocol)"/>
    <param name="frame_id" value="imu_link"/>
    <param name="expected_rate" value="$(arg expected_rate)" unless="$(eval expected_rate == '')"/>
    <param name="witmotion_rate" value="$(arg witmotion_rate)"/>
    <param name="witmotion_save" value="$(arg witmotion_save)"/>
  </node>
  <include file="$(dirname)/pipeline.launch">
    <arg name="driver" value="false"/>
    <arg name="placement" value="$(arg placement)"/>
    <arg name="calibration" value="$(arg calibration)"/>
    <arg name="walker_height" value="$(arg walker_height)"/>
    <arg name="map" value="$(arg map)"/>
    <arg name="initial_mode" value="$(arg initial_mode)"/>
  </include>
</launch>
