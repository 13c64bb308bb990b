#include "pdr_localization/wall_map.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pdr_localization/grid_traversal.h"

namespace pdr_localization {

std::string WallMapConfig::validate() const {
  std::ostringstream err;
  if (occupied_threshold < 1 || occupied_threshold > 100) {
    err << "occupied_threshold = " << occupied_threshold << " is outside [1, 100]";
  } else if (!(inflation_radius >= 0.0) || !std::isfinite(inflation_radius)) {
    err << "inflation_radius = " << inflation_radius << " m is outside [0, inf)";
  }
  return err.str();
}

WallMap::WallMap(const OccupancyGrid& grid, const WallMapConfig& config)
    : grid_(grid), config_(config) {
  const std::string error = config.validate();
  if (!error.empty()) throw std::invalid_argument("WallMapConfig: " + error);
  const int w = grid.width(), h = grid.height();
  std::vector<uint8_t> raw(grid.data().size(), 0);
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const int v = grid.data()[k];
    const bool unknown = v < 0 || v > 100;
    raw[k] = unknown ? config.unknown_is_wall : v >= config.occupied_threshold;
  }
  wall_ = raw;
  const double r = config.inflation_radius / grid.resolution();
  if (r > 0.0) {
    // Stamp a disk around every wall cell that borders a non-wall cell (interior wall cells add
    // nothing new).
    const int ri = static_cast<int>(std::floor(r));
    std::vector<Eigen::Vector2i> disk;
    for (int dj = -ri; dj <= ri; ++dj) {
      for (int di = -ri; di <= ri; ++di) {
        if (di * di + dj * dj <= r * r) disk.emplace_back(di, dj);
      }
    }
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        if (!raw[grid.index(i, j)]) continue;
        bool border = false;
        for (int dj = -1; dj <= 1 && !border; ++dj) {
          for (int di = -1; di <= 1 && !border; ++di) {
            const int ni = i + di, nj = j + dj;
            border = grid.contains(ni, nj) && !raw[grid.index(ni, nj)];
          }
        }
        if (!border) continue;
        for (const auto& d : disk) {
          const int ni = i + d.x(), nj = j + d.y();
          if (grid.contains(ni, nj)) wall_[grid.index(ni, nj)] = 1;
        }
      }
    }
  }
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (wall_[grid.index(i, j)]) {
        ++wall_count_;
      } else {
        free_cells_.emplace_back(i, j);
      }
    }
  }
}

bool WallMap::isFree(const Eigen::Vector2d& world) const {
  const Eigen::Vector2i c = grid_.cellOf(world);
  return !isWallCell(c.x(), c.y());
}

bool WallMap::segmentCrossesWall(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const bool all_free = traverseSegment(grid_.worldToGrid(a), grid_.worldToGrid(b),
                                        [this](int i, int j) { return !isWallCell(i, j); });
  return !all_free;
}

}  // namespace pdr_localization
