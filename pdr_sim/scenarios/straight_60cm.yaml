name: straight_60cm
description: >
  The paper's experiment (Table 3): fifty steps of 60 cm in a straight line, the length set by
  floor tiles, so every step has the same length.
step_length: 0.60
cadence: 1.8
walker: {height: 1.75, length_sd: 0.0, cadence_sd: 0.03}
start: [2.0, 2.0]
straight: {steps: 50, heading_deg: 0}
