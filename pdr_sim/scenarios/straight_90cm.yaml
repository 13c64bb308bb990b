name: straight_90cm
description: >
  The paper's experiment (Table 3): fifty long steps of 90 cm in a straight line, the length set by
  floor tiles, so every step has the same length.
step_length: 0.90
cadence: 2.0
walker: {height: 1.75, length_sd: 0.0, cadence_sd: 0.03}
start: [2.0, 2.0]
straight: {steps: 50, heading_deg: 0}
