#include "site1_configuration.h"

#include <cmath>
#include <stdexcept>

#include "pdr_localization/io/map_io.h"
#include "pdr_localization/map_image.h"

namespace pdr_localization {
namespace site1 {

OccupancyGrid walkwayGrid(const std::string& map_yaml, double free_thresh) {
  MapMetadata meta = io::readMapYaml(map_yaml);
  meta.free_thresh = free_thresh;
  return occupancyFromImage(flattenAlpha(io::readImage(meta.image_path)), meta);
}

std::vector<BuildingConstants> leaveOneOut(const std::vector<WalkFit>& fits) {
  std::vector<BuildingConstants> loo;
  for (std::size_t i = 0; i < fits.size(); ++i)
    loo.push_back(fitBuilding(fits, static_cast<long>(i)));
  return loo;
}

double leaveOneOutStepConstant(const offline::OfflineConfig& config, const BuildingConstants& loo) {
  return offline::stepConstant(config.step_length) * loo.step_scale;
}

offline::OfflineConfig withStepConstant(offline::OfflineConfig config, double constant) {
  offline::setStepConstant(&config.step_length, constant);
  return config;
}

ParticleFilterConfig withStartHeadingPrior(ParticleFilterConfig base,
                                           const BuildingConstants& loo) {
  base.heading_offset_prior = true;
  base.heading_offset_mean = loo.heading_offset_mean;
  base.heading_offset_sigma = loo.heading_offset_sigma;
  return base;
}

ParticleFilterConfig withFieldObservation(ParticleFilterConfig base, const BuildingConstants& loo,
                                          double mag_sigma) {
  if (loo.field_walks == 0 || !std::isfinite(loo.mag_north_yaw))
    throw std::invalid_argument("the field observed (sigma " + std::to_string(mag_sigma) +
                                " rad): no other walk carried the field, mag_north_yaw unknown");
  base.mag_observation = true;
  base.mag_north_yaw = loo.mag_north_yaw;
  base.mag_sigma = mag_sigma;
  return base;
}

}  // namespace site1
}  // namespace pdr_localization
