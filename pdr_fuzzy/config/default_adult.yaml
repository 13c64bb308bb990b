# Default step-length rule base for an average adult (1.70 m), waist IMU.
# Written by scripts/design_default_adult.py; design: README.md, "The default base".
name: default_adult
description: >
  Mamdani max-min base encoding the inverted pendulum L = 2 K sqrt(2 l h - h^2),
  h = S / (4 pi f) the waist's vertical excursion, l = 0.53 x 1.70 m, K = 1.25
  (Zijlstra and Hof 2003), at the term centres; output terms on a 5 cm grid.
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
  length:  # step length; term LNNN is designed around NNN cm
    unit: m
    range: [0.1, 1.6]
    centroid_resolution: 10000  # used only if a term is gaussian
    terms:
      - {name: L025, shape: triangle, params: [0.2, 0.25, 0.3]}
      - {name: L030, shape: triangle, params: [0.25, 0.3, 0.35]}
      - {name: L035, shape: triangle, params: [0.3, 0.35, 0.4]}
      - {name: L040, shape: triangle, params: [0.35, 0.4, 0.45]}
      - {name: L045, shape: triangle, params: [0.4, 0.45, 0.5]}
      - {name: L050, shape: triangle, params: [0.45, 0.5, 0.55]}
      - {name: L055, shape: triangle, params: [0.5, 0.55, 0.6]}
      - {name: L060, shape: triangle, params: [0.55, 0.6, 0.65]}
      - {name: L065, shape: triangle, params: [0.6, 0.65, 0.7]}
      - {name: L070, shape: triangle, params: [0.65, 0.7, 0.75]}
      - {name: L075, shape: triangle, params: [0.7, 0.75, 0.8]}
      - {name: L080, shape: triangle, params: [0.75, 0.8, 0.85]}
      - {name: L085, shape: triangle, params: [0.8, 0.85, 0.9]}
      - {name: L090, shape: triangle, params: [0.85, 0.9, 0.95]}
      - {name: L095, shape: triangle, params: [0.9, 0.95, 1]}
      - {name: L100, shape: triangle, params: [0.95, 1, 1.05]}
      - {name: L105, shape: triangle, params: [1, 1.05, 1.1]}
      - {name: L110, shape: triangle, params: [1.05, 1.1, 1.15]}
      - {name: L115, shape: triangle, params: [1.1, 1.15, 1.2]}
      - {name: L120, shape: triangle, params: [1.15, 1.2, 1.25]}
      - {name: L125, shape: triangle, params: [1.2, 1.25, 1.3]}
      - {name: L135, shape: triangle, params: [1.3, 1.35, 1.4]}
      - {name: L155, shape: triangle, params: [1.5, 1.55, 1.6]}
rules:  # Figure 12 layout: rows = frequency terms, columns = strength terms
  columns: [FAINT, VERY_WEAK, WEAK, RATHER_WEAK, MEDIUM, RATHER_STRONG, STRONG, VERY_STRONG, EXTREME]
  rows:
    VERY_SLOW:   [L035, L050, L065, L080, L095, L110, L120, L135, L155]
    SLOW:        [L030, L045, L060, L070, L085, L095, L110, L120, L135]
    RATHER_SLOW: [L030, L040, L055, L065, L075, L085, L100, L110, L125]
    NORMAL:      [L025, L035, L050, L060, L070, L080, L090, L100, L115]
    FAST:        [L025, L035, L045, L055, L065, L075, L085, L095, L105]
    VERY_FAST:   [L025, L030, L040, L050, L060, L070, L080, L085, L100]
