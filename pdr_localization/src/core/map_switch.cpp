#include "pdr_localization/map_switch.h"

#include <stdexcept>

namespace pdr_localization {

bool parseMapSwitchMode(const std::string& name, MapSwitchMode* mode) {
  if (name == "redraw") {
    *mode = MapSwitchMode::kRedraw;
  } else if (name == "keep") {
    *mode = MapSwitchMode::kKeepParticles;
  } else {
    return false;
  }
  return true;
}

const char* mapSwitchModeName(MapSwitchMode mode) {
  return mode == MapSwitchMode::kRedraw ? "redraw" : "keep";
}

MapSwitchResult switchMap(std::unique_ptr<ParticleFilter> current,
                          std::shared_ptr<const WallMap> walls, const ParticleFilterConfig& config,
                          std::shared_ptr<const MotionModel> motion, std::uint64_t seed,
                          double reference_heading, MapSwitchMode mode) {
  if (!walls || walls->freeCells().empty()) {
    throw std::invalid_argument(
        "the map has no free cell (check occupied_threshold / unknown_is_wall)");
  }
  auto constraint = std::make_shared<WallConstraint>(walls);
  MapSwitchResult r;
  r.carried = current && current->initialized();
  if (r.carried && mode == MapSwitchMode::kKeepParticles) {
    current->replaceConstraint(constraint);
    r.filter = std::move(current);
    return r;
  }
  r.filter =
      std::make_unique<ParticleFilter>(config, std::move(motion), constraint, RandomEngine(seed));
  if (r.carried) {
    const PoseEstimate& previous = current->estimate();
    const Eigen::Matrix3d cov =
        previous.covariance +
        Eigen::Vector3d(kRedrawPositionVariance, kRedrawPositionVariance, kRedrawYawVariance)
            .asDiagonal()
            .toDenseMatrix();
    r.filter->initGaussian(Eigen::Vector3d(previous.x, previous.y, previous.yaw), cov,
                           reference_heading);
  }
  return r;
}

}  // namespace pdr_localization
