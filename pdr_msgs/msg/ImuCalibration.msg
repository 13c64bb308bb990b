# The sensor error model the attitude stage applies to every raw sample (Lai et al. 2015, eq. 1-3),
# published latched on imu/calibration so a recording says which calibration produced it.
# Per triad: y = K T u + b, corrected as u = T^-1 K^-1 (y - b); T = [[1,0,0],[az,1,0],[-ay,ax,1]].
# The gyro's corrected rate is then rotated into the accelerometer's frame by
# gyro_frame_rotation (rotation vector [rad] from the accelerometer frame to the gyro frame, as
# pdr_calibrate fits it; zero when not fitted).
std_msgs/Header header
string source                         # the calibration file, or "parameters", or "none"
float64[3] accel_scale                # [raw units per m/s^2]
float64[3] accel_bias                 # [raw units]
float64[3] accel_nonorthogonality     # [rad] alpha_x, alpha_y, alpha_z
float64[3] gyro_scale                 # [raw units per rad/s]
float64[3] gyro_bias                  # [raw units]
float64[3] gyro_nonorthogonality      # [rad]
float64[3] gyro_frame_rotation        # [rad] rotation vector
