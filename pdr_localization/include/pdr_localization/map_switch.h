// A new map under a running particle filter (the walker changed floor: floor_tracker's `floor`,
// map_loader's next slice). The particle_filter node and pdr_offline --barometer both call
// switchMap, so that offline equals live. ROS-free.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "pdr_localization/motion_model.h"
#include "pdr_localization/particle_filter.h"
#include "pdr_localization/wall_map.h"

namespace pdr_localization {

enum class MapSwitchMode {
  // A new filter (seeded afresh) drawn as a Gaussian around the running estimate, its covariance
  // widened by kRedrawPositionVariance / kRedrawYawVariance: the particles' learned step scales
  // start again from the motion model's prior.
  kRedraw,
  // The same particles (position, heading offset, step scale, weight) now weighed by the new
  // map's walls: nothing learned is lost; particles that stand in a wall of the new floor die at
  // the next step.
  kKeepParticles,
};
// "redraw" | "keep"; false on any other name.
bool parseMapSwitchMode(const std::string& name, MapSwitchMode* mode);
const char* mapSwitchModeName(MapSwitchMode mode);

constexpr double kRedrawPositionVariance = 0.04;  // [m^2] added to x and y
constexpr double kRedrawYawVariance = 0.01;       // [rad^2] added to yaw

struct MapSwitchResult {
  std::unique_ptr<ParticleFilter> filter;  // on the new walls, never null
  bool carried = false;  // the running estimate went over; false: a new, uninitialised filter
                         // (the caller applies its initial mode)
};

// `current` may be null or uninitialised (then a new filter is returned, uninitialised).
// reference_heading: the heading source's current heading (dead reckoning's), for the redraw.
// Throws std::invalid_argument when the new map has no free cell.
MapSwitchResult switchMap(std::unique_ptr<ParticleFilter> current,
                          std::shared_ptr<const WallMap> walls, const ParticleFilterConfig& config,
                          std::shared_ptr<const MotionModel> motion, std::uint64_t seed,
                          double reference_heading, MapSwitchMode mode);

}  // namespace pdr_localization
