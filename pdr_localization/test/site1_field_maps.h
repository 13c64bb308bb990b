// site1_breakdown's feasibility checks of a map of the magnetic field built from the other walks
// of a site-1 style dataset (leave-one-out, as the building constants are): its direction
// (--field-map) and its magnitude (--norm-map). Measurement code for pdr_localization/doc/site1.md,
// not part of the suite.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "pdr_localization/motion_model.h"
#include "pdr_localization/trace_evaluation.h"

namespace pdr_localization {

// One walk as the breakdown holds it: its steps (lengths in m, headings in rad in the heading
// source's frame), its surveyed points, and the field per step.
struct Site1Walk {
  std::string id;
  std::vector<StepInput> steps;
  std::vector<Waypoint> wps;
  double rotation;
  double scale;                   // least-squares scale of the track onto the waypoints
  std::vector<double> norm, dip;  // field per step
  // --walk-dir: the walking direction relative to the device's forward axis [rad] over the
  // whole walk, its first 10 steps, and by the window-demeaned covariance (walkDirection).
  double delta = NAN, delta10 = NAN, delta_pca = NAN, delta_quad = NAN, linearity = NAN;
  double delta_half1 = NAN, delta_half2 = NAN;
  // The steps with each heading + delta over the 21 steps around it.
  std::vector<StepInput> local_steps{};
};

// The walk's heading offset from its field's direction averaged over the walk, with the map's north
// a constant (the other walks' mean) or read from a map of the other walks' field direction in
// cells of `cell` m; prints median and p90 over the walks.
void printFieldDirectionMap(const std::vector<Site1Walk>& walks, double cell);

// Whether a map of the other walks' field magnitude |B| and vertical part B_z in cells of `cell`
// m tells positions apart: the residual at the surveyed position and at positions displaced by
// 3, 6, 12 m, and how often the surveyed track fits better than the same track rotated about its
// start by 5, 10, 20 degrees. Prints the figures.
void printFieldNormMap(const std::vector<Site1Walk>& walks, double cell, unsigned seed);

}  // namespace pdr_localization
