# 20 x 4 m: a corridor 2 m wide (y in [1, 3]) closed at both ends, for the node tests.
image: corridor.pgm
resolution: 0.1
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
