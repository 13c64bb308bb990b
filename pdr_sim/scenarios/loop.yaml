name: loop
description: >
  A visit of the default building (maps/exhibition_hall.yaml), like the paper's Figure 13: in
  through the entrance lobby, west along the corridor, through the north-west, north-middle and
  north-east rooms by their side doors, back along the corridor and out to the entrance. 97.5 m
  a lap; with --duration the walker turns at the entrance and walks it again.
step_length: 0.70
cadence: 1.8
walker: {height: 1.75, length_sd: 0.04, cadence_sd: 0.03}
start: [20.0, 3.0]
route:
  - {to: [20.0, 15.0]}
  - {to: [6.5, 15.0]}
  - {to: [6.5, 24.75]}
  - {to: [33.5, 24.75], step_length: 0.65}
  - {to: [33.5, 15.0]}
  - {to: [20.0, 15.0], step_length: 0.75, cadence: 1.9}
  - {to: [20.0, 3.0]}
repeat: true
