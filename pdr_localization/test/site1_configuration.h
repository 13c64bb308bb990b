// The site-1 filter configuration that test_site1_own_steps measures and site1_breakdown
// reproduces (pdr_localization/doc/site1.md): one definition for both, so that the breakdown's
// figures are the test's with the documented command. Measurement code, not part of the suite.
//   - the walkways map: map.yaml's image (alpha flattened) read with another free_thresh;
//   - the leave-one-out building constants of each walk (fitBuilding without it);
//   - the step model's constant of each walk: the model's default times the other walks' median
//     track scale (the steps are then run again with it: the model's own variance is not scaled);
//   - the filter told the magnetic start-heading prior and the field's map yaw from them.
#pragma once

#include <string>
#include <vector>

#include "pdr_localization/building_constants.h"
#include "pdr_localization/occupancy_grid.h"
#include "pdr_localization/offline/survey_pipeline.h"
#include "pdr_localization/particle_filter.h"

namespace pdr_localization {
namespace site1 {

// The plan of `map_yaml` read with free_thresh `free_thresh` (a user's own map.yaml with that
// value; 0.05: only the near-white walkways free), the transparent pixels over white.
OccupancyGrid walkwayGrid(const std::string& map_yaml, double free_thresh);

// Walk i's constants from the walks but i (fitBuilding(fits, i)), for every walk.
std::vector<BuildingConstants> leaveOneOut(const std::vector<WalkFit>& fits);

// The step constant (offline::stepConstant) of `config`'s model times the other walks' median
// track scale: what the walk's steps are run again with.
double leaveOneOutStepConstant(const offline::OfflineConfig& config, const BuildingConstants& loo);

// `config` with the step constant `constant` (offline::setStepConstant).
offline::OfflineConfig withStepConstant(offline::OfflineConfig config, double constant);

// `base` with the magnetic start-heading prior (loo's heading_offset_mean and _sigma).
ParticleFilterConfig withStartHeadingPrior(ParticleFilterConfig base, const BuildingConstants& loo);

// `base` with the field through the walk observed at each step (loo's mag_north_yaw, per-step
// sigma mag_sigma > 0 [rad]). Throws std::invalid_argument when no other walk carried the field.
ParticleFilterConfig withFieldObservation(ParticleFilterConfig base, const BuildingConstants& loo,
                                          double mag_sigma);

}  // namespace site1
}  // namespace pdr_localization
