# A calibration in pdr_calibrate's format, for the attitude node rostest: raw accelerometer counts
# (about 1000 per m/s^2) and a gyro in deg/s with a fitted frame rotation. The numbers are
# invented; test_attitude_calibration.cpp writes them again by hand and distorts its samples with
# them, so a node that ignored or misread the file would not give the true values back.
accelerometer:
  scale: [1000.0, 1020.0, 980.0]
  bias: [50.0, -30.0, 20.0]
  nonorthogonality: [0.010, -0.020, 0.015]
gyroscope:
  scale: [57.3, 58.0, 56.5]
  bias: [0.5, -0.3, 0.2]
  nonorthogonality: [0.005, 0.010, -0.008]
  frame_rotation: [0.010, -0.020, 0.030]
