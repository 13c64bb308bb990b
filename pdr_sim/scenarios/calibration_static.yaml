name: calibration_static
description: >
  The multi-position static calibration (paper section 2.3): the module held still in 18
  orientations whose gravity directions cover the sphere, 4 s each, turned by hand between them.
poses: {sphere: 18}
hold: 4.0
move: 2.0
still_before: 10.0
