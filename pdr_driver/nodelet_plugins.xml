<library path="lib/libpdr_driver_nodelets">
  <class name="pdr_driver/ImuDriverNodelet" type="pdr_driver::ImuDriverNodelet"
         base_class_type="nodelet::Nodelet">
    <description>imu_driver as a nodelet: a serial, RFCOMM or TCP IMU stream to imu/data_raw,
      imu/mag and pdr/step_events, with reconnect and diagnostics.</description>
  </class>
</library>
