# Default step-length rule base for an average adult (1.70 m), waist IMU.
# Written by scripts/design_default_adult.py; design: README.md, "The default base".
name: default_adult
description: >
  Mamdani max-min base encoding L = 0.4718 (pi f S)^(1/4) m at the term
  centres (Weinberg with p2p = pi f S; 0.415 h at normal cadence for h = 1.70 m).
reference_height: 1.7  # [m] the estimator scales the output by height / 1.70
model_std: 0.05        # [m] per-step length error of an untuned base
inputs:
  frequency:  # step frequency = 1 / step period
    unit: Hz
    range: [0.5, 3.5]
    terms:
      - {name: VERY_SLOW, shape: trapezoid, params: [0.5, 0.5, 1.2, 1.5]}
      - {name: SLOW, shape: triangle, params: [1.2, 1.5, 1.8]}
      - {name: NORMAL, shape: triangle, params: [1.5, 1.8, 2.1]}
      - {name: FAST, shape: triangle, params: [1.8, 2.1, 2.4]}
      - {name: VERY_FAST, shape: trapezoid, params: [2.1, 2.4, 3.5, 3.5]}
  strength:  # integral over the step of | |specific force| - g |
    unit: m/s
    range: [0, 4]
    terms:
      - {name: VERY_WEAK, shape: trapezoid, params: [0, 0, 0.3, 0.6]}
      - {name: WEAK, shape: triangle, params: [0.3, 0.6, 0.9]}
      - {name: MEDIUM, shape: triangle, params: [0.6, 0.9, 1.2]}
      - {name: STRONG, shape: triangle, params: [0.9, 1.2, 1.5]}
      - {name: VERY_STRONG, shape: trapezoid, params: [1.2, 1.5, 4, 4]}
output:
  length:  # step length
    unit: m
    range: [0.1, 1.5]
    centroid_resolution: 10000  # used only if a term is gaussian
    terms:
      - {name: VERY_SHORT, shape: triangle, params: [0.25, 0.35, 0.45]}
      - {name: SHORT, shape: triangle, params: [0.35, 0.45, 0.55]}
      - {name: RATHER_SHORT, shape: triangle, params: [0.45, 0.55, 0.65]}
      - {name: MEDIUM, shape: triangle, params: [0.55, 0.65, 0.75]}
      - {name: RATHER_LONG, shape: triangle, params: [0.65, 0.75, 0.85]}
      - {name: LONG, shape: triangle, params: [0.75, 0.85, 0.95]}
      - {name: VERY_LONG, shape: triangle, params: [0.85, 0.95, 1.05]}
rules:  # Figure 12 layout: rows = frequency terms, columns = strength terms
  columns: [VERY_WEAK, WEAK, MEDIUM, STRONG, VERY_STRONG]
  rows:
    VERY_SLOW: [SHORT       , RATHER_SHORT, MEDIUM      , MEDIUM      , RATHER_LONG]
    SLOW:      [RATHER_SHORT, MEDIUM      , MEDIUM      , RATHER_LONG , RATHER_LONG]
    NORMAL:    [RATHER_SHORT, MEDIUM      , RATHER_LONG , RATHER_LONG , LONG]
    FAST:      [RATHER_SHORT, MEDIUM      , RATHER_LONG , RATHER_LONG , LONG]
    VERY_FAST: [RATHER_SHORT, MEDIUM      , RATHER_LONG , LONG        , LONG]
