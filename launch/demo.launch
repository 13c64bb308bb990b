<launch>
  <!-- The demo: the emulator stands in for the module on a pseudo-terminal, speaking the device
       protocol, and streams a simulated walk (a bag from `./pdr simulate`) at real-time pace; the
       whole pipeline runs behind it in the default building. `make demo` runs this headless. -->
  <arg name="bag"/>                                  <!-- the walk to stream (imu/data_raw) -->
  <arg name="protocol" default="pdr"/>
  <arg name="link" default="/tmp/pdr_demo_imu"/>    <!-- where the emulator links its pty -->
  <arg name="record" default=""/>                    <!-- result bag to write; empty = none -->
  <arg name="rviz" default="false"/>
  <arg name="initial_x" default="20.0"/>             <!-- the loop scenario's start -->
  <arg name="initial_y" default="3.0"/>
  <arg name="initial_yaw" default="1.5708"/>
  <arg name="start_delay" default="4.0"/>            <!-- [s] before the emulator streams -->
  <arg name="nodelets" default="true"/>              <!-- false: one process per component -->

  <!-- Live, on wall time: also on a master where replay.launch left /use_sim_time true
       (the nodes would wait for a /clock that never comes). -->
  <param name="/use_sim_time" value="false"/>
  <node pkg="pdr_sim" type="imu_emulator" name="imu_emulator" required="true" output="screen"
        args="--bag $(arg bag) --pty --link $(arg link) --protocol $(arg protocol) --start-delay $(arg start_delay)"/>

  <include file="$(dirname)/pipeline.launch">
    <arg name="port" value="$(arg link)"/>
    <arg name="protocol" value="$(arg protocol)"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="initial_mode" value="pose"/>
    <arg name="initial_x" value="$(arg initial_x)"/>
    <arg name="initial_y" value="$(arg initial_y)"/>
    <arg name="initial_yaw" value="$(arg initial_yaw)"/>
  </include>

  <node pkg="rosbag" type="record" name="record" if="$(eval record != '')"
        args="-O $(arg record) pdr/pose pdr/steps pdr/step_events pdr/odom pdr/path pdr/smoothed_path particlecloud imu/data imu/heading imu/calibration pdr/forward_velocity pdr/moving_index tf tf_static map"/>
  <!-- Step markers with their lengths and the IMU's tilt, for pdr.rviz. -->
  <node pkg="pdr_launch" type="rviz_markers" name="rviz_markers" if="$(arg rviz)"/>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/pdr.rviz" if="$(arg rviz)"/>
</launch>
