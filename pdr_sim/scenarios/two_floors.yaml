name: two_floors
description: >
  Up the stairs of the two-floor building (maps/exhibition_hall_2floors.bt, 4 m storeys,
  floor_bounds [0, 4, 8]): west along the ground floor's corridor to the stairs at its west end
  (x < 3 m, free on both floors), two flights of 2 m (10 steps of 0.28 m tread and 0.20 m rise
  each, rise/run 0.71) with a landing between them, then east along the upper gallery and north
  through the upper floor's door at x = 15 m into its room: on the ground floor that door is a
  wall (the corridor's north side), so a filter on the wrong floor's map loses its particles.
  The module's barometer runs at 25 Hz.
step_length: 0.70
cadence: 1.8
walker: {height: 1.75, length_sd: 0.04, cadence_sd: 0.03}
sensor:
  # Noise 1 Pa: five times the BMP280's best setting (0.19 Pa), between its datasheet's "floor
  # change detection" (6.4 cm = 0.76 Pa) and "drop detection" (20.8 cm = 2.5 Pa) settings, for
  # the body's motion and the building's air; an offset within the part's +-100 Pa absolute
  # accuracy and a weather drift of 10 Pa/h; whole pascals as WitMotion's 0x56 frame sends.
  barometer: {rate: 25, noise_sd: 1.0, offset: 40, drift: 10, resolution: 1}
start: [14.0, 13.7]
start_z: 0.0
still_before: 8.0
route:
  - {to: [1.0, 13.7]}
  - {to: [1.0, 16.5], z: 2.0, step_length: 0.28, cadence: 1.6}
  - {to: [2.2, 16.5], step_length: 0.30, cadence: 1.6}
  - {to: [2.2, 13.7], z: 4.0, step_length: 0.28, cadence: 1.6}
  - {to: [15.0, 13.7]}
  - {to: [15.0, 22.0]}
