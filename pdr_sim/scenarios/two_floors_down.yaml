name: two_floors_down
description: >
  two_floors walked back: down the stairs of the two-floor building
  (maps/exhibition_hall_2floors.bt, 4 m storeys, floor_bounds [0, 4, 8]). From the upper
  floor's room south through its door at x = 15 m (a wall on the ground floor), west along the
  upper gallery, down the two flights of 2 m at the west end (x < 3 m, 10 steps of 0.28 m tread
  and 0.20 m rise each, rise/run 0.71, a landing between them), then east along the ground
  floor's corridor. The module's barometer runs at 25 Hz.
step_length: 0.70
cadence: 1.8
walker: {height: 1.75, length_sd: 0.04, cadence_sd: 0.03}
sensor:
  # As two_floors: 1 Pa noise, an offset within the BMP280's +-100 Pa, 10 Pa/h of weather,
  # whole pascals as WitMotion's 0x56 frame sends.
  barometer: {rate: 25, noise_sd: 1.0, offset: 40, drift: 10, resolution: 1}
start: [15.0, 21.0]
start_z: 4.0
still_before: 8.0
route:
  - {to: [15.0, 13.7]}
  - {to: [2.2, 13.7]}
  - {to: [2.2, 16.5], z: 2.0, step_length: 0.28, cadence: 1.6}
  - {to: [1.0, 16.5], step_length: 0.30, cadence: 1.6}
  - {to: [1.0, 13.7], z: 0.0, step_length: 0.28, cadence: 1.6}
  - {to: [14.0, 13.7]}
