<launch>
  <!-- The live system: a real IMU module on a serial port (Bluetooth rfcomm tty, USB serial,
       RFCOMM socket or TCP bridge) through the whole pipeline.
       roslaunch launch/pdr.launch port:=/dev/rfcomm0 protocol:=witmotion rviz:=true
       Several walkers on one master: one include each with its own ns and frame_prefix. -->
  <arg name="ns" default="/"/>
  <arg name="frame_prefix" default=""/>
  <arg name="port" default="/dev/rfcomm0"/>          <!-- or serial://, rfcomm://MAC/1, ble://MAC, tcp://host:port, udp://:port -->
  <arg name="protocol" default="witmotion"/>         <!-- witmotion | pdr | csv -->
  <arg name="witmotion_rate" default="0"/>           <!-- [Hz] written to a WitMotion module; 0: as it is -->
  <arg name="witmotion_save" default="false"/>       <!-- true: also saved in the module's flash -->
  <arg name="expected_rate" default=""/>             <!-- [Hz] for diagnostics; empty: witmotion_rate or 100 -->
  <!-- pdr fit-building's building.yaml: placement, step method, step model and constant, the
       magnetic start heading, start-heading prior and field observation (pipeline.launch) -->
  <arg name="building" default=""/>
  <arg name="placement" default="$(eval '' if building else 'waist')"/>  <!-- waist | handheld -->
  <arg name="calibration" default=""/>               <!-- pdr calibrate's YAML (accel + gyro) -->
  <arg name="walker_height" default="$(eval '' if building else '1.75')"/>  <!-- [m] -->
  <!-- fuzzy | weinberg | kim | constant | height; handheld: height (the fuzzy base reads a pelvis sensor) -->
  <arg name="step_model" default="$(eval '' if building else 'height' if placement == 'handheld' else 'fuzzy')"/>
  <arg name="rule_base" default=""/>                 <!-- your tuned base (pdr tune-step-length) -->
  <arg name="map" default="$(dirname)/../maps/exhibition_hall.yaml"/>
  <arg name="floor_bounds" default="[0.0, 2.0]"/>       <!-- OctoMap maps: floor heights [m] -->
  <arg name="floor" default="0"/>
  <arg name="barometer" default="false"/>            <!-- true: floor from imu/pressure (floor_tracker) -->
  <arg name="map_switch" default="redraw"/>          <!-- a new floor: redraw | keep the particles (pipeline.launch) -->
  <arg name="air_temperature" default="20.0"/>       <!-- [degC] indoor air, floor_tracker's height scale -->
  <arg name="flatten_alpha" default="false"/>        <!-- true: transparent map pixels are white -->
  <arg name="magnetic_heading" default="false"/>     <!-- phones: start heading from the field -->
  <arg name="map_magnetic_offset" default="0.0"/>    <!-- [rad] map yaw of magnetic east -->
  <arg name="map_magnetic_offset_sigma" default="0.3"/>
  <arg name="mag_hard_iron" default=""/>             <!-- running: the nodes' hard-iron estimate -->
  <arg name="mag_offset" default=""/>                <!-- "[x, y, z]" [T]: a known hard-iron offset -->
  <arg name="mag_offset_file" default=""/>           <!-- the same from pdr_offline's mag_offset.yaml -->
  <arg name="mag_offset_store" default=""/>          <!-- phone.yaml: read at start, running's estimate kept in it -->
  <arg name="mag_offset_store_interval" default=""/> <!-- [s] between its writes (default 30) -->
  <arg name="field_observation" default="false"/>    <!-- the field through the walk observed -->
  <arg name="field_sigma" default="0.5"/>            <!-- [rad] per step -->
  <arg name="initial_mode" default="wait"/>          <!-- wait: set it with rviz's 2D Pose Estimate -->
  <arg name="initial_x" default="0.0"/>
  <arg name="initial_y" default="0.0"/>
  <arg name="initial_yaw" default="0.0"/>
  <arg name="max_particles" default="2000"/>
  <arg name="smooth" default="false"/>               <!-- true: pdr/smoothed_path in rviz too -->
  <arg name="smooth_period" default="5.0"/>          <!-- [s] of walk between its recomputations -->
  <arg name="mount_x" default="0.0"/>
  <arg name="mount_y" default="0.0"/>
  <arg name="mount_z" default="1.0"/>                <!-- [m] a belt IMU sits about 1 m high -->
  <arg name="mount_roll" default="0.0"/>
  <arg name="mount_pitch" default="0.0"/>
  <arg name="mount_yaw" default="0.0"/>
  <arg name="rviz" default="false"/>
  <arg name="nodelets" default="true"/>              <!-- false: one process per component -->

  <!-- Live, on wall time: also on a master where replay.launch left /use_sim_time true
       (the nodes would wait for a /clock that never comes). -->
  <param name="/use_sim_time" value="false"/>
  <group ns="$(arg ns)">
    <include file="$(dirname)/pipeline.launch" pass_all_args="true"/>
    <!-- Step markers with their lengths and the IMU's tilt, for pdr.rviz. -->
    <node pkg="pdr_launch" type="rviz_markers" name="rviz_markers" if="$(arg rviz)">
      <param name="base_frame" value="$(arg frame_prefix)base_link"/>
    </node>
  </group>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/pdr.rviz" if="$(arg rviz)"/>
</launch>
