<!-- Step-length estimation: pdr/step_events -> pdr/steps. -->
<launch>
  <arg name="model" default="fuzzy" doc="fuzzy | weinberg | kim | constant | height"/>
  <arg name="rule_base" default="$(find pdr_fuzzy)/config/default_adult.yaml"/>
  <arg name="walker_height" default="0.0" doc="[m], 0 = not given"/>
  <node pkg="pdr_fuzzy" type="step_length_node" name="step_length" output="screen" required="true">
    <param name="model" value="$(arg model)"/>
    <param name="rule_base" value="$(arg rule_base)"/>
    <param name="walker_height" value="$(arg walker_height)"/>
  </node>
</launch>
