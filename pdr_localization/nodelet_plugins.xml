<library path="lib/libpdr_localization_nodelets">
  <class name="pdr_localization/MapLoaderNodelet" type="pdr_localization::MapLoaderNodelet"
         base_class_type="nodelet::Nodelet">
    <description>map_loader as a nodelet: a map_server YAML or an OctoMap floor, latched on
      map and map_metadata.</description>
  </class>
  <class name="pdr_localization/DeadReckoningNodelet"
         type="pdr_localization::DeadReckoningNodelet" base_class_type="nodelet::Nodelet">
    <description>dead_reckoning as a nodelet: pdr/steps to pdr/odom and tf odom to
      base_link.</description>
  </class>
  <class name="pdr_localization/ParticleFilterNodelet"
         type="pdr_localization::ParticleFilterNodelet" base_class_type="nodelet::Nodelet">
    <description>particle_filter as a nodelet: the map-constrained step particle filter with
      amcl's interface.</description>
  </class>
</library>
