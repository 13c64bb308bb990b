#include "pdr_localization/occupancy_grid.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pdr_localization {

OccupancyGrid::OccupancyGrid(const GridInfo& info, int8_t fill) : info_(info) {
  if (info.width <= 0 || info.height <= 0) {
    throw std::invalid_argument("OccupancyGrid: size must be positive, got " +
                                std::to_string(info.width) + " x " + std::to_string(info.height));
  }
  if (!(info.resolution > 0.0) || !std::isfinite(info.resolution)) {
    throw std::invalid_argument("OccupancyGrid: resolution must be > 0 m, got " +
                                std::to_string(info.resolution));
  }
  data_.assign(static_cast<std::size_t>(info.width) * static_cast<std::size_t>(info.height), fill);
  cos_yaw_ = std::cos(info.origin_yaw);
  sin_yaw_ = std::sin(info.origin_yaw);
  if (info.origin_yaw == 0.0) {  // keep grid <-> world exact for the common unrotated case
    cos_yaw_ = 1.0;
    sin_yaw_ = 0.0;
  }
}

Eigen::Vector2d OccupancyGrid::gridToWorld(const Eigen::Vector2d& grid) const {
  const double gx = grid.x() * info_.resolution;
  const double gy = grid.y() * info_.resolution;
  return Eigen::Vector2d(info_.origin_x + cos_yaw_ * gx - sin_yaw_ * gy,
                         info_.origin_y + sin_yaw_ * gx + cos_yaw_ * gy);
}

Eigen::Vector2i OccupancyGrid::cellOf(const Eigen::Vector2d& world) const {
  const Eigen::Vector2d g = worldToGrid(world);
  return Eigen::Vector2i(static_cast<int>(std::floor(g.x())), static_cast<int>(std::floor(g.y())));
}

}  // namespace pdr_localization
