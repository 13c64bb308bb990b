<launch>
  <!-- The processing chain behind a device port: driver, attitude, steps, step length, dead
       reckoning, map and particle filter, and the mounting transform. Included by pdr.launch
       (a live module) and demo.launch (the emulator). All names are relative: push a namespace
       around it for several walkers on one master. -->
  <arg name="driver" default="true"/>              <!-- false: imu/data_raw comes from a bag -->
  <arg name="port" default="/dev/rfcomm0"/>
  <arg name="protocol" default="witmotion"/>
  <arg name="placement" default="waist"/>
  <arg name="walker_height" default="1.75"/>
  <arg name="step_model" default="fuzzy"/>
  <arg name="rule_base" default=""/>
  <arg name="map" default="$(dirname)/../maps/exhibition_hall.yaml"/>
  <arg name="initial_mode" default="wait"/>   <!-- wait (rviz 2D Pose Estimate) | pose | position | global -->
  <arg name="initial_x" default="0.0"/>
  <arg name="initial_y" default="0.0"/>
  <arg name="initial_yaw" default="0.0"/>
  <arg name="max_particles" default="2000"/>
  <arg name="seed" default="1"/>
  <!-- Frame names: several walkers on one master share `map` and prefix their own frames. -->
  <arg name="frame_prefix" default=""/>
  <!-- The IMU's pose on the walker (base_link -> imu_link). -->
  <arg name="mount_x" default="0.0"/>
  <arg name="mount_y" default="0.0"/>
  <arg name="mount_z" default="0.0"/>
  <arg name="mount_roll" default="0.0"/>
  <arg name="mount_pitch" default="0.0"/>
  <arg name="mount_yaw" default="0.0"/>

  <!-- nodelets:=true (default): every component is a nodelet in one manager, samples handed over
       as shared pointers without serialisation; nodelets:=false: one process per component (the
       same classes as standalone nodes). Either way the names, topics and parameters are the same:
       the parameters are set here under each component's name, outside its node element. -->
  <arg name="nodelets" default="true"/>
  <arg name="manager" default="pdr_manager"/>
  <arg name="num_worker_threads" default="2"/>
  <!-- bond:=true keeps nodelet's bond heartbeats between each loader process and the manager
       (the loader exits when the manager dies); off by default: they cost CPU all the time and
       roslaunch stops the manager and the loaders together anyway. -->
  <arg name="bond" default="false"/>
  <arg name="_no_bond" value="$(eval '' if bond else '--no-bond')"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" if="$(arg nodelets)">
    <param name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </node>

  <group if="$(arg driver)">
    <param name="imu_driver/port" value="$(arg port)"/>
    <param name="imu_driver/protocol" value="$(arg protocol)"/>
    <param name="imu_driver/frame_id" value="$(arg frame_prefix)imu_link"/>
    <param name="imu_driver/expected_rate" value="100.0"/>
    <node pkg="nodelet" type="nodelet" name="imu_driver" respawn="true" if="$(arg nodelets)"
          args="load pdr_driver/ImuDriverNodelet $(arg manager) $(arg _no_bond)"/>
    <node pkg="pdr_driver" type="imu_driver" name="imu_driver" respawn="true"
          unless="$(arg nodelets)"/>
  </group>

  <param name="attitude/placement" value="$(arg placement)"/>
  <node pkg="nodelet" type="nodelet" name="attitude" if="$(arg nodelets)"
        args="load pdr_fusion/AttitudeNodelet $(arg manager) $(arg _no_bond)"/>
  <node pkg="pdr_fusion" type="attitude_node" name="attitude" unless="$(arg nodelets)"/>

  <param name="steps/placement" value="$(arg placement)"/>
  <node pkg="nodelet" type="nodelet" name="steps" if="$(arg nodelets)"
        args="load pdr_fusion/StepNodelet $(arg manager) $(arg _no_bond)"/>
  <node pkg="pdr_fusion" type="step_node" name="steps" unless="$(arg nodelets)"/>

  <param name="step_length/model" value="$(arg step_model)"/>
  <param name="step_length/walker_height" value="$(arg walker_height)"/>
  <param name="step_length/rule_base" value="$(arg rule_base)" unless="$(eval rule_base == '')"/>
  <node pkg="nodelet" type="nodelet" name="step_length" if="$(arg nodelets)"
        args="load pdr_fuzzy/StepLengthNodelet $(arg manager) $(arg _no_bond)"/>
  <node pkg="pdr_fuzzy" type="step_length_node" name="step_length" unless="$(arg nodelets)"/>

  <param name="dead_reckoning/odom_frame" value="$(arg frame_prefix)odom"/>
  <param name="dead_reckoning/base_frame" value="$(arg frame_prefix)base_link"/>
  <node pkg="nodelet" type="nodelet" name="dead_reckoning" if="$(arg nodelets)"
        args="load pdr_localization/DeadReckoningNodelet $(arg manager) $(arg _no_bond)"/>
  <node pkg="pdr_localization" type="dead_reckoning" name="dead_reckoning"
        unless="$(arg nodelets)"/>

  <param name="map_loader/map_file" value="$(arg map)"/>
  <node pkg="nodelet" type="nodelet" name="map_loader" if="$(arg nodelets)"
        args="load pdr_localization/MapLoaderNodelet $(arg manager) $(arg _no_bond)"/>
  <node pkg="pdr_localization" type="map_loader" name="map_loader" unless="$(arg nodelets)"/>

  <group ns="particle_filter">
    <param name="initial_mode" value="$(arg initial_mode)"/>
    <param name="initial_pose_x" value="$(arg initial_x)"/>
    <param name="initial_pose_y" value="$(arg initial_y)"/>
    <param name="initial_pose_a" value="$(arg initial_yaw)"/>
    <param name="max_particles" value="$(arg max_particles)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="odom_frame_id" value="$(arg frame_prefix)odom"/>
    <param name="base_frame_id" value="$(arg frame_prefix)base_link"/>
  </group>
  <node pkg="nodelet" type="nodelet" name="particle_filter" if="$(arg nodelets)"
        args="load pdr_localization/ParticleFilterNodelet $(arg manager) $(arg _no_bond)"/>
  <node pkg="pdr_localization" type="particle_filter" name="particle_filter"
        unless="$(arg nodelets)"/>

  <node pkg="pdr_launch" type="static_transform" name="imu_mount">
    <param name="parent_frame" value="$(arg frame_prefix)base_link"/>
    <param name="child_frame" value="$(arg frame_prefix)imu_link"/>
    <param name="x" value="$(arg mount_x)"/>
    <param name="y" value="$(arg mount_y)"/>
    <param name="z" value="$(arg mount_z)"/>
    <param name="roll" value="$(arg mount_roll)"/>
    <param name="pitch" value="$(arg mount_pitch)"/>
    <param name="yaw" value="$(arg mount_yaw)"/>
  </node>
</launch>
