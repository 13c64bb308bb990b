# Default step-length rule base for an average adult (1.70 m), waist IMU.
# Written by scripts/design_default_adult.py; design: README.md, "The default base".
name: default_adult
description: >
  Mamdani max-min base encoding the inverted pendulum with its step-to-step
  transition, L = sqrt(K l S / (2 f)) (the strength S is twice the vertical
  velocity change v L / (K l) of the arc), l = 0.53 x 1.70 m, K = 1.25
  (Zijlstra and Hof 2003), at the term centres; output terms on a 2.5 cm grid.
reference_height: 1.7  # [m] other heights: dynamic similarity (README)
model_std: 0.05        # [m] per-step length error of an untuned base
inputs:
  frequency:  # step frequency = 1 / step period
    unit: Hz
    range: [0.5, 3.5]
    terms:
      - {name: VERY_SLOW, shape: trapezoid, params: [0.5, 0.5, 1, 1.3]}
      - {name: SLOW, shape: triangle, params: [1, 1.3, 1.6]}
      - {name: RATHER_SLOW, shape: triangle, params: [1.3, 1.6, 1.9]}
      - {name: NORMAL, shape: triangle, params: [1.6, 1.9, 2.2]}
      - {name: FAST, shape: triangle, params: [1.9, 2.2, 2.6]}
      - {name: VERY_FAST, shape: trapezoid, params: [2.2, 2.6, 3.5, 3.5]}
  strength:  # integral over the step of | |specific force| - g |
    unit: m/s
    range: [0, 5]
    terms:
      - {name: FAINT, shape: trapezoid, params: [0, 0, 0.15, 0.3]}
      - {name: VERY_WEAK, shape: triangle, params: [0.15, 0.3, 0.5]}
      - {name: WEAK, shape: triangle, params: [0.3, 0.5, 0.75]}
      - {name: RATHER_WEAK, shape: triangle, params: [0.5, 0.75, 1.05]}
      - {name: MEDIUM, shape: triangle, params: [0.75, 1.05, 1.4]}
      - {name: RATHER_STRONG, shape: triangle, params: [1.05, 1.4, 1.8]}
      - {name: STRONG, shape: triangle, params: [1.4, 1.8, 2.3]}
      - {name: VERY_STRONG, shape: triangle, params: [1.8, 2.3, 3]}
      - {name: EXTREME, shape: trapezoid, params: [2.3, 3, 5, 5]}
output:
  length:  # step length; term LNNNN is designed around NNNN mm
    unit: m
    range: [0.1, 1.6]
    centroid_resolution: 10000  # used only if a term is gaussian
    terms:
      - {name: L0175, shape: triangle, params: [0.125, 0.175, 0.225]}
      - {name: L0200, shape: triangle, params: [0.15, 0.2, 0.25]}
      - {name: L0225, shape: triangle, params: [0.175, 0.225, 0.275]}
      - {name: L0250, shape: triangle, params: [0.2, 0.25, 0.3]}
      - {name: L0275, shape: triangle, params: [0.225, 0.275, 0.325]}
      - {name: L0300, shape: triangle, params: [0.25, 0.3, 0.35]}
      - {name: L0325, shape: triangle, params: [0.275, 0.325, 0.375]}
      - {name: L0350, shape: triangle, params: [0.3, 0.35, 0.4]}
      - {name: L0375, shape: triangle, params: [0.325, 0.375, 0.425]}
      - {name: L0400, shape: triangle, params: [0.35, 0.4, 0.45]}
      - {name: L0425, shape: triangle, params: [0.375, 0.425, 0.475]}
      - {name: L0450, shape: triangle, params: [0.4, 0.45, 0.5]}
      - {name: L0475, shape: triangle, params: [0.425, 0.475, 0.525]}
      - {name: L0525, shape: triangle, params: [0.475, 0.525, 0.575]}
      - {name: L0550, shape: triangle, params: [0.5, 0.55, 0.6]}
      - {name: L0575, shape: triangle, params: [0.525, 0.575, 0.625]}
      - {name: L0600, shape: triangle, params: [0.55, 0.6, 0.65]}
      - {name: L0625, shape: triangle, params: [0.575, 0.625, 0.675]}
      - {name: L0650, shape: triangle, params: [0.6, 0.65, 0.7]}
      - {name: L0675, shape: triangle, params: [0.625, 0.675, 0.725]}
      - {name: L0700, shape: triangle, params: [0.65, 0.7, 0.75]}
      - {name: L0725, shape: triangle, params: [0.675, 0.725, 0.775]}
      - {name: L0775, shape: triangle, params: [0.725, 0.775, 0.825]}
      - {name: L0800, shape: triangle, params: [0.75, 0.8, 0.85]}
      - {name: L0825, shape: triangle, params: [0.775, 0.825, 0.875]}
      - {name: L0875, shape: triangle, params: [0.825, 0.875, 0.925]}
      - {name: L0900, shape: triangle, params: [0.85, 0.9, 0.95]}
      - {name: L0950, shape: triangle, params: [0.9, 0.95, 1]}
      - {name: L1000, shape: triangle, params: [0.95, 1, 1.05]}
      - {name: L1025, shape: triangle, params: [0.975, 1.025, 1.075]}
      - {name: L1150, shape: triangle, params: [1.1, 1.15, 1.2]}
      - {name: L1300, shape: triangle, params: [1.25, 1.3, 1.35]}
rules:  # Figure 12 layout: rows = frequency terms, columns = strength terms
  columns: [FAINT, VERY_WEAK, WEAK, RATHER_WEAK, MEDIUM, RATHER_STRONG, STRONG, VERY_STRONG, EXTREME]
  rows:
    VERY_SLOW:   [L0300, L0400, L0525, L0650, L0775, L0900, L1000, L1150, L1300]
    SLOW:        [L0250, L0350, L0475, L0575, L0675, L0775, L0875, L1000, L1150]
    RATHER_SLOW: [L0225, L0325, L0425, L0525, L0600, L0700, L0800, L0900, L1025]
    NORMAL:      [L0200, L0300, L0375, L0475, L0550, L0650, L0725, L0825, L0950]
    FAST:        [L0200, L0275, L0350, L0450, L0525, L0600, L0675, L0775, L0875]
    VERY_FAST:   [L0175, L0250, L0325, L0400, L0475, L0550, L0625, L0700, L0800]
