<library path="lib/libpdr_fuzzy_nodelets">
  <class name="pdr_fuzzy/StepLengthNodelet" type="pdr_fuzzy::StepLengthNodelet"
         base_class_type="nodelet::Nodelet">
    <description>step_length_node as a nodelet: pdr/step_events to pdr/steps (Mamdani fuzzy or
      baseline step length).</description>
  </class>
</library>
