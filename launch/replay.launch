<launch>
  <!-- Replay of a recording with simulated time (rosbag play publishing the clock) and, with
       rerun:=true, the pipeline again from imu/data_raw (the recorded outputs are then left
       out of the playback); rviz shows it.
       roslaunch launch/replay.launch bag:=walk.bag [rerun:=true] [rviz:=true]
       Two floors: rerun:=true map:=maps/exhibition_hall_2floors.bt floor_bounds:="[0, 4, 8]"
       barometer:=true [map_switch:=keep] -->
  <arg name="bag"/>
  <arg name="rerun" default="false"/>
  <arg name="rate" default="1.0"/>
  <arg name="rviz" default="true"/>
  <arg name="building" default=""/>  <!-- rerun: pdr fit-building's building.yaml (pipeline.launch) -->
  <arg name="placement" default="$(eval '' if building else 'waist')"/>
  <arg name="calibration" default=""/>
  <arg name="walker_height" default="$(eval '' if building else '1.75')"/>
  <arg name="map" default="$(dirname)/../maps/exhibition_hall.yaml"/>
  <arg name="initial_mode" default="wait"/>
  <arg name="initial_x" default="0.0"/>
  <arg name="initial_y" default="0.0"/>
  <arg name="initial_yaw" default="0.0"/>
  <arg name="smooth" default="false"/>  <!-- rerun: also pdr/smoothed_path (complete once the bag ends) -->
  <arg name="smooth_period" default="5.0"/>  <!-- [s] of walk between its recomputations -->
  <!-- rerun on a building of several floors (pipeline.launch): an OctoMap map's floor heights
       [m], the start floor, barometer:=true the floors from the bag's imu/pressure
       (floor_tracker), what a new floor does to the filter (redraw | keep) and the indoor air
       temperature [degC]. -->
  <arg name="floor_bounds" default="[0.0, 2.0]"/>
  <arg name="floor" default="0"/>
  <arg name="barometer" default="false"/>
  <arg name="map_switch" default="redraw"/>
  <arg name="air_temperature" default="20.0"/>

  <param name="use_sim_time" value="true"/>

  <!-- Showing recorded outputs: play everything. -->
  <node pkg="rosbag" type="play" name="play" required="true" unless="$(arg rerun)"
        args="--clock -r $(arg rate) $(arg bag)"/>
  <!-- Re-running: play only the raw sensor data and compute the rest again. -->
  <group if="$(arg rerun)">
    <node pkg="rosbag" type="play" name="play" required="true"
          args="--clock -r $(arg rate) --topics imu/data_raw imu/mag imu/pressure --bags $(arg bag)"/>
    <include file="$(dirname)/pipeline.launch">
      <arg name="driver" value="false"/>
      <arg name="building" value="$(arg building)"/>
      <arg name="placement" value="$(arg placement)"/>
      <arg name="calibration" value="$(arg calibration)"/>
      <arg name="walker_height" value="$(arg walker_height)"/>
      <arg name="map" value="$(arg map)"/>
      <arg name="initial_mode" value="$(arg initial_mode)"/>
      <arg name="initial_x" value="$(arg initial_x)"/>
      <arg name="initial_y" value="$(arg initial_y)"/>
      <arg name="initial_yaw" value="$(arg initial_yaw)"/>
      <arg name="smooth" value="$(arg smooth)"/>
      <arg name="smooth_period" value="$(arg smooth_period)"/>
      <arg name="floor_bounds" value="$(arg floor_bounds)"/>
      <arg name="floor" value="$(arg floor)"/>
      <arg name="barometer" value="$(arg barometer)"/>
      <arg name="map_switch" value="$(arg map_switch)"/>
      <arg name="air_temperature" value="$(arg air_temperature)"/>
    </include>
  </group>
  <!-- Step markers with their lengths and the IMU's tilt, for pdr.rviz. -->
  <node pkg="pdr_launch" type="rviz_markers" name="rviz_markers" if="$(arg rviz)"/>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/pdr.rviz" if="$(arg rviz)"/>
</launch>
