// site1_breakdown's candidate offline smoothers (--smoothers), measured against the causal filter
// and the genealogy smoother (ParticleFilter::smoothedTrack) of the same run: a fixed-lag
// genealogy estimate, two-pass estimates (the filter run again from the start with the first
// pass's heading-offset posterior as its prior) and forward-filter backward-simulation (Godsill,
// Doucet and West 2004). Measurement code for pdr_localization/doc/site1.md, not part of the suite.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "pdr_localization/particle_filter.h"
#include "pdr_localization/trace_evaluation.h"

namespace pdr_localization {

struct SmootherCandidates {
  std::vector<int> lags{10, 20, 40};  // fixed-lag genealogy, steps
  bool two_pass = true;
  int ffbsi_trajectories = 0;  // 0: no backward simulation
};

// The errors at the later waypoints (waypointErrors) of each candidate's track, by name; "causal"
// and "genealogy" are the forward run's estimate and smoothedTrack() (as evaluateTrace computes
// them: the same seed and initialisation, start_yaw unknown). filter_config.keep_lineage is set
// here.
std::map<std::string, std::vector<double>> candidateSmootherErrors(
    const std::vector<StepInput>& steps, const std::vector<Waypoint>& waypoints,
    std::shared_ptr<const MapConstraint> constraint, ParticleFilterConfig filter_config,
    const StepMotionConfig& motion_config, uint64_t seed, double start_sigma,
    const SmootherCandidates& which);

}  // namespace pdr_localization
