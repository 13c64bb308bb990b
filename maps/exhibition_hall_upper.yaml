# The default building's upper floor (maps/generate_exhibition_hall.py): 40 m x 30 m.
image: exhibition_hall_upper.pgm
resolution: 0.05
origin: [-1.0, -1.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
