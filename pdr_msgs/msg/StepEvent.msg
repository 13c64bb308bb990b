# One detected step, as the step detector (or a module's on-board firmware) reports it.
# header.stamp: the moment the step ended (the next heel strike), ROS time.
# header.frame_id: the IMU frame the step was detected in.
std_msgs/Header header

uint32 index                 # step number since the detector started, from 0
float64 period               # [s] duration of this step
float64 frequency            # [Hz] 1 / period
float64 frequency_variance   # [Hz^2]
float64 strength             # [m/s] integral over the step of |specific force| - g (gravity removed)
float64 strength_variance    # [m^2/s^2]
float64 vertical_p2p         # [m/s^2] peak-to-peak vertical acceleration over the step (Weinberg, Kim)
float64 heading              # [rad] ENU yaw of the walking direction: 0 = east (x), counter-clockwise
float64 heading_variance     # [rad^2]
bool heading_valid           # false when the input had no gyroscope (accelerometer-only recording)
float64 length_onboard       # [m] length computed by the module itself; 0 when not given
float64 field_yaw            # [rad] yaw of the horizontal magnetic field over the step, in the
                             # frame of `heading` (a map filter's heading observation)
bool field_valid             # false without a magnetometer (field_yaw is then 0)
