<!-- Map, dead reckoning and the particle filter on pdr/steps. rviz: "2D Pose Estimate" publishes
     initialpose and starts the filter (initial_mode wait). -->
<launch>
  <arg name="map" doc="map_server YAML or OctoMap .bt/.ot"/>
  <arg name="floor_bounds" default="[0.0, 2.0]" doc="heights [m] bounding the floors of an OctoMap"/>
  <arg name="floor" default="0"/>
  <arg name="flatten_alpha" default="false" doc="composite transparent pixels over white"/>
  <arg name="unknown_heading" default="false" doc="initialpose gives the position only"/>
  <arg name="particles" default="5000"/>
  <arg name="seed" default="0"/>
  <arg name="smooth" default="false" doc="also pdr/smoothed_path: the track smoothed over the walk so far"/>
  <arg name="smooth_period" default="5.0" doc="[s] of walk between the smoothed track's recomputations"/>
  <arg name="building" default="" doc="pdr fit-building's building.yaml: the start-heading prior and field observation"/>

  <node pkg="pdr_localization" type="map_loader" name="map_loader">
    <param name="map_file" value="$(arg map)"/>
    <rosparam param="floor_bounds" subst_value="true">$(arg floor_bounds)</rosparam>
    <param name="floor" value="$(arg floor)"/>
    <param name="flatten_alpha" value="$(arg flatten_alpha)"/>
  </node>
  <node pkg="pdr_localization" type="dead_reckoning" name="dead_reckoning"/>
  <node pkg="pdr_localization" type="particle_filter" name="particle_filter">
    <param name="max_particles" value="$(arg particles)"/>
    <param name="unknown_heading" value="$(arg unknown_heading)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="smooth" value="$(arg smooth)"/>
    <param name="smooth_period" value="$(arg smooth_period)"/>
    <param name="building_file" value="$(arg building)" unless="$(eval building == '')"/>
  </node>
</launch>
