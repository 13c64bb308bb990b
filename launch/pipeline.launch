<launch>
  <!-- The processing chain behind a device port: driver, attitude, steps, step length, dead
       reckoning, map and particle filter, and the mounting transform. Included by pdr.launch
       (a live module) and demo.launch (the emulator). All names are relative: push a namespace
       around it for several walkers on one master. -->
  <arg name="driver" default="true"/>              <!-- false: imu/data_raw comes from a bag -->
  <arg name="port" default="/dev/rfcomm0"/>
  <arg name="protocol" default="witmotion"/>
  <!-- WitMotion modules: the output rate [Hz] the driver writes to the module after every
       connect (imu_driver ~witmotion_rate: 0.2-200 Hz as WitMotion's codes go; 0 leaves the
       module as it is), and whether it saves it in the module's flash. expected_rate: the rate
       the driver's diagnostics check against; empty: witmotion_rate when set, else 100 Hz. -->
  <arg name="witmotion_rate" default="0"/>
  <arg name="witmotion_save" default="false"/>
  <arg name="expected_rate" default=""/>
  <!-- pdr fit-building's building.yaml: its placement, step method, step model and constant,
       magnetic start heading, start-heading prior and field observation, read by the nodes
       themselves (~building_file). Without it placement, walker_height and step_model default
       to waist, 1.75 and fuzzy (handheld: height); with it they are left to the file, and one
       given that says otherwise stops the node naming both. -->
  <arg name="building" default=""/>
  <arg name="placement" default="$(eval '' if building else 'waist')"/>
  <arg name="calibration" default=""/>            <!-- pdr_calibrate's YAML; empty: none -->
  <arg name="walker_height" default="$(eval '' if building else '1.75')"/>
  <arg name="step_model" default="$(eval '' if building else 'height' if placement == 'handheld' else 'fuzzy')"/>
  <arg name="rule_base" default=""/>
  <arg name="map" default="$(dirname)/../maps/exhibition_hall.yaml"/>
  <!-- OctoMap buildings (.bt/.ot): the floors' height bounds [m] and the floor to start on (the
       `floor` topic switches); e.g. maps/exhibition_hall_2floors.bt floor_bounds:="[0, 4, 8]". -->
  <arg name="floor_bounds" default="[0.0, 2.0]"/>
  <arg name="floor" default="0"/>
  <!-- true: floor_tracker follows floor changes from the barometer (imu/pressure: a WitMotion
       module's 0x56 frames) and publishes `floor` (latched), which map_loader and particle_filter
       follow; it starts on `floor` and reads the same floor_bounds (pdr_localization/README.md). -->
  <arg name="barometer" default="false"/>
  <!-- What a new floor's map does to the running particle filter (particle_filter ~map_switch):
       redraw (the default: a new cloud around the estimate, the step scales learned so far start
       again) | keep (the same particles, scales and weights on the new floor's walls). Measured
       on the simulated two-floor walk in pdr_localization/README.md ("Floors offline"). -->
  <arg name="map_switch" default="redraw"/>
  <!-- barometer:=true: the building's indoor air temperature [degC], the pressure-to-height
       scale of floor_tracker (~air_temperature: 0.34 % of a storey per degree). floor_tracker's
       other parameters (its hold and smoothing times, the rest re-referencing) are the tracker's
       own, left at their defaults here; the storey heights are floor_bounds. -->
  <arg name="air_temperature" default="20.0"/>
  <!-- true: composite the map image's transparent pixels over white (plans whose walkways are
       transparent, which map_server's rule reads as walls; map_loader warns when it sees one). -->
  <arg name="flatten_alpha" default="false"/>
  <!-- Magnetic start heading (a phone in a building whose plan's rotation from magnetic north is
       known, pdr_localization/README.md "Site 1"): the steps' headings start from the
       magnetometer, and the filter draws its particles' headings around map_magnetic_offset
       instead of uniformly. The offset is the map yaw of magnetic east [rad] (0 when the plan's
       x axis points to magnetic east; site 1: about 0.05), its sigma the uncertainty [rad]. -->
  <arg name="magnetic_heading" default="false"/>
  <arg name="map_magnetic_offset" default="0.0"/>
  <arg name="map_magnetic_offset_sigma" default="0.3"/>
  <!-- The field through the walk as a weak observation of the filter's heading offset (each
       step's field direction, step_node from imu/mag): the field's map yaw is north,
       pi/2 + map_magnetic_offset; field_sigma per step [rad]. -->
  <!-- The magnetometer's hard-iron offset (a phone's own field) taken from the field both nodes
       read: running (their causal running estimate, pdr_fusion's README), none; empty: the
       nodes' default (none) or the building file's mag_hard_iron. -->
  <arg name="mag_hard_iron" default=""/>
  <!-- A hard-iron offset known beforehand, "[x, y, z]" in tesla (the phone's, from an earlier
       walk: pdr_offline prints it, or writes it as a file: mag_offset_file): taken from every reading, or with
       mag_hard_iron:=running the running estimate's start; empty: none. -->
  <arg name="mag_offset" default=""/>
  <!-- The same from a file as pdr_offline writes it (its mag-offset-out option): heading: {mag_offset: [...]}. -->
  <arg name="mag_offset_file" default=""/>
  <!-- A phone's offset kept across sessions, a file as mag_offset_file's (heading/mag_offset_store
       on both fusion nodes): read at the start when it is there; with mag_hard_iron:=running
       attitude_node writes its running estimate into it (every mag_offset_store_interval seconds
       of data, and at shutdown); empty: none. -->
  <arg name="mag_offset_store" default=""/>
  <arg name="mag_offset_store_interval" default=""/>   <!-- [s] empty: the node's default (30) -->
  <arg name="field_observation" default="false"/>
  <arg name="field_sigma" default="0.5"/>
  <arg name="initial_mode" default="wait"/>   <!-- wait (rviz 2D Pose Estimate) | pose | position | global -->
  <arg name="initial_x" default="0.0"/>
  <arg name="initial_y" default="0.0"/>
  <arg name="initial_yaw" default="0.0"/>
  <arg name="max_particles" default="2000"/>
  <arg name="seed" default="1"/>
  <arg name="smooth" default="false"/>        <!-- true: pdr/smoothed_path (the track smoothed over the walk) -->
  <arg name="smooth_period" default="5.0"/>   <!-- [s] of walk between its recomputations -->
  <!-- Frame names: several walkers on one master share `map` and prefix their own frames. -->
  <arg name="frame_prefix" default=""/>
  <!-- The IMU's pose on the walker (base_link -> imu_link). -->
  <arg name="mount_x" default="0.0"/>
  <arg name="mount_y" default="0.0"/>
  <arg name="mount_z" default="0.0"/>
  <arg name="mount_roll" default="0.0"/>
  <arg name="mount_pitch" default="0.0"/>
  <arg name="mount_yaw" default="0.0"/>

  <!-- nodelets:=true (default): every component is a nodelet in one process (nodelet_pipeline,
       a nodelet manager that loads them itself), samples handed over as shared pointers without
       serialisation; nodelets:=false: one process per component (the same classes as standalone
       nodes). Either way the names, topics and parameters are the same: the parameters are set
       here under each component's name, outside its node element. -->
  <arg name="nodelets" default="true"/>
  <arg name="manager" default="pdr_manager"/>
  <arg name="num_worker_threads" default="2"/>

  <group if="$(arg nodelets)">
    <param name="$(arg manager)/num_worker_threads" value="$(arg num_worker_threads)"/>
    <group ns="$(arg manager)/nodelets">
      <param name="imu_driver" value="pdr_driver/ImuDriverNodelet" if="$(arg driver)"/>
      <param name="attitude" value="pdr_fusion/AttitudeNodelet"/>
      <param name="steps" value="pdr_fusion/StepNodelet"/>
      <param name="step_length" value="pdr_fuzzy/StepLengthNodelet"/>
      <param name="dead_reckoning" value="pdr_localization/DeadReckoningNodelet"/>
      <param name="map_loader" value="pdr_localization/MapLoaderNodelet"/>
      <param name="particle_filter" value="pdr_localization/ParticleFilterNodelet"/>
    </group>
    <node pkg="pdr_launch" type="nodelet_pipeline" name="$(arg manager)"/>
  </group>
  <group unless="$(arg nodelets)">
    <node pkg="pdr_driver" type="imu_driver" name="imu_driver" respawn="true" if="$(arg driver)"/>
    <node pkg="pdr_fusion" type="attitude_node" name="attitude"/>
    <node pkg="pdr_fusion" type="step_node" name="steps"/>
    <node pkg="pdr_fuzzy" type="step_length_node" name="step_length"/>
    <node pkg="pdr_localization" type="dead_reckoning" name="dead_reckoning"/>
    <node pkg="pdr_localization" type="map_loader" name="map_loader"/>
    <node pkg="pdr_localization" type="particle_filter" name="particle_filter"/>
  </group>

  <!-- The components' parameters. -->
  <!-- Only with the driver: a launch that starts its own (split.launch, on the walker's
       machine) sets these itself, and a second set here would override its port. -->
  <group ns="imu_driver" if="$(arg driver)">
    <param name="port" value="$(arg port)"/>
    <param name="protocol" value="$(arg protocol)"/>
    <param name="frame_id" value="$(arg frame_prefix)imu_link"/>
    <param name="expected_rate" value="$(arg expected_rate)" unless="$(eval expected_rate == '')"/>
    <param name="witmotion_rate" value="$(arg witmotion_rate)"/>
    <param name="witmotion_save" value="$(arg witmotion_save)"/>
  </group>
  <group unless="$(eval building == '')">
    <param name="attitude/building_file" value="$(arg building)"/>
    <param name="steps/building_file" value="$(arg building)"/>
    <param name="step_length/building_file" value="$(arg building)"/>
    <param name="particle_filter/building_file" value="$(arg building)"/>
  </group>
  <param name="attitude/placement" value="$(arg placement)" unless="$(eval placement == '')"/>
  <param name="attitude/calibration_file" value="$(arg calibration)"
         unless="$(eval calibration == '')"/>
  <group ns="attitude/heading" if="$(arg magnetic_heading)">
    <param name="use_magnetometer" value="true"/>
    <param name="mag_initial_yaw" value="true"/>
    <param name="mag_gain" value="0.0"/>  <!-- the start only: pulling along the walk did not help -->
  </group>
  <group unless="$(eval mag_hard_iron == '')">
    <param name="attitude/heading/mag_hard_iron" value="$(arg mag_hard_iron)"/>
    <param name="steps/heading/mag_hard_iron" value="$(arg mag_hard_iron)"/>
  </group>
  <group unless="$(eval mag_offset == '')">
    <rosparam param="attitude/heading/mag_offset" subst_value="true">$(arg mag_offset)</rosparam>
    <rosparam param="steps/heading/mag_offset" subst_value="true">$(arg mag_offset)</rosparam>
  </group>
  <group unless="$(eval mag_offset_file == '')">
    <rosparam command="load" file="$(arg mag_offset_file)" ns="attitude"/>
    <rosparam command="load" file="$(arg mag_offset_file)" ns="steps"/>
  </group>
  <group unless="$(eval mag_offset_store == '')">
    <param name="attitude/heading/mag_offset_store" type="str" value="$(arg mag_offset_store)"/>
    <param name="steps/heading/mag_offset_store" type="str" value="$(arg mag_offset_store)"/>
  </group>
  <param name="attitude/heading/mag_offset_store_interval" value="$(arg mag_offset_store_interval)"
         unless="$(eval mag_offset_store_interval == '')"/>
  <param name="steps/placement" value="$(arg placement)" unless="$(eval placement == '')"/>
  <group ns="step_length">
    <param name="model" value="$(arg step_model)" unless="$(eval step_model == '')"/>
    <param name="walker_height" value="$(arg walker_height)" unless="$(eval walker_height == '')"/>
    <param name="rule_base" value="$(arg rule_base)" unless="$(eval rule_base == '')"/>
  </group>
  <group ns="dead_reckoning">
    <param name="odom_frame" value="$(arg frame_prefix)odom"/>
    <param name="base_frame" value="$(arg frame_prefix)base_link"/>
  </group>
  <param name="map_loader/map_file" value="$(arg map)"/>
  <rosparam param="map_loader/floor_bounds" subst_value="true">$(arg floor_bounds)</rosparam>
  <param name="map_loader/floor" value="$(arg floor)"/>
  <param name="map_loader/flatten_alpha" value="$(arg flatten_alpha)"/>
  <group ns="particle_filter">
    <param name="initial_mode" value="$(arg initial_mode)"/>
    <param name="initial_pose_x" value="$(arg initial_x)"/>
    <param name="initial_pose_y" value="$(arg initial_y)"/>
    <param name="initial_pose_a" value="$(arg initial_yaw)"/>
    <param name="max_particles" value="$(arg max_particles)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="smooth" value="$(arg smooth)"/>
    <param name="smooth_period" value="$(arg smooth_period)"/>
    <param name="map_switch" value="$(arg map_switch)"/>
    <!-- barometer:=true: the steps on stairs (climbing or falling faster than 0.1 m/s) get a
         wider length sigma, as in pdr_offline with its barometer option (climb_detector.h). -->
    <param name="barometer" value="$(arg barometer)"/>
    <param name="air_temperature" value="$(arg air_temperature)"/>
    <group if="$(arg magnetic_heading)">
      <param name="heading_offset_prior" value="true"/>
      <param name="heading_offset_mean" value="$(arg map_magnetic_offset)"/>
      <param name="heading_offset_sigma" value="$(arg map_magnetic_offset_sigma)"/>
    </group>
    <group if="$(arg field_observation)">
      <param name="mag_observation" value="true"/>
      <param name="mag_north_yaw" value="$(eval (pi / 2 + map_magnetic_offset + pi) % (2 * pi) - pi)"/>
      <param name="mag_sigma" value="$(arg field_sigma)"/>
    </group>
    <param name="odom_frame_id" value="$(arg frame_prefix)odom"/>
  </group>

  <node pkg="pdr_localization" type="floor_tracker" name="floor_tracker" if="$(arg barometer)">
    <rosparam param="floor_bounds" subst_value="true">$(arg floor_bounds)</rosparam>
    <param name="floor" value="$(arg floor)"/>
    <param name="air_temperature" value="$(arg air_temperature)"/>
  </node>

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
