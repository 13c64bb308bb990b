<library path="lib/libpdr_fusion_nodelets">
  <class name="pdr_fusion/AttitudeNodelet" type="pdr_fusion::AttitudeNodelet"
         base_class_type="nodelet::Nodelet">
    <description>attitude_node as a nodelet: imu/data_raw [+ imu/mag] to imu/data and
      imu/heading (second-order complementary filter, heading, calibration).</description>
  </class>
  <class name="pdr_fusion/StepNodelet" type="pdr_fusion::StepNodelet"
         base_class_type="nodelet::Nodelet">
    <description>step_node as a nodelet: imu/data to pdr/step_events.</description>
  </class>
</library>
