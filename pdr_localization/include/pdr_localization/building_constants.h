// The building's (and the placement's) constants from surveyed walks: what a phone walk in a new
// building needs before the filter can use its magnetometer and its step lengths.
//   - the map's rotation from the magnetic start heading (the floor plan's north arrow and the
//     local declination): the start-heading prior's mean and sigma (particle_filter
//     ~heading_offset_mean, ~heading_offset_sigma, with the steps' headings magnetic);
//   - the map yaw of the horizontal field through the walks (~mag_north_yaw);
//   - the step-length scale of the placement: the median least-squares scale of the walks'
//     tracks onto their surveyed points (the step model's constant is multiplied by it).
// Each walk gives its own values (fitWalk: the oracle rotation of its dead-reckoned track, the
// field's map yaw over its surveyed span, its track scale); the building's are their circular
// means and median (fitBuilding), optionally without one walk (leave-one-out, so that a walk is
// never evaluated with constants fitted to itself). ROS-free (std + Eigen).
#pragma once

#include <cstddef>
#include <vector>

#include "pdr_fusion/building/building_file.h"
#include "pdr_localization/motion_model.h"
#include "pdr_localization/trace_evaluation.h"

namespace pdr_localization {

// One surveyed walk: the pipeline's steps (headings in the magnetic start frame, mag_yaw the
// field's direction in that frame, NaN where not measured) and the surveyor's points.
struct SurveyedWalk {
  std::vector<StepInput> steps;
  std::vector<Waypoint> waypoints;  // at least 2, sorted by time
};

// One walk's own values.
struct WalkFit {
  double rotation = 0.0;   // [rad] map yaw - the steps' heading frame (oracleDeadReckoningErrors)
  double scale = 0.0;      // trackScale: surveyed distance / stepped distance; NaN: no motion
  double field_yaw = 0.0;  // [rad] map yaw of the horizontal field: circular mean over the steps
                           // between the first and last surveyed points of mag_yaw + rotation
  std::size_t field_steps = 0;  // steps that carried the field (0: field_yaw is meaningless)
};

// Throws std::invalid_argument with fewer than 2 waypoints.
WalkFit fitWalk(const SurveyedWalk& walk);

// The constants as building.yaml holds them (pdr_fusion/building/building_file.h).
using BuildingConstants = pdr_fusion::building::BuildingConstants;

// The constants from `walks` without walk `leave_out` (-1: all of them). Throws
// std::invalid_argument when fewer than 2 walks remain, or none with a finite scale.
BuildingConstants fitBuilding(const std::vector<WalkFit>& walks, long leave_out = -1);

}  // namespace pdr_localization
