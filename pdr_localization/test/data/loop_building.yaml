# A building file for the simulated exhibition hall (offline_equals_live_building.test,
# building_file_refused.test): constants chosen by hand, not fitted, each unlike the nodes'
# defaults (kim with its own constant, the magnetic start heading, the prior and the field), so
# that a node that did not take the file would give other steps and poses.
walks: 3
placement: waist
step_method: forward_velocity
step_model: kim
step_constant: 0.65
step_scale: 1.076
heading_offset_mean: 0.02
heading_offset_sigma: 0.3
mag_north_yaw: 1.5708
mag_sigma: 0.5
