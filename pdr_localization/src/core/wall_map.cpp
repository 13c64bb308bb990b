#include "pdr_localization/wall_map.h"

#include <algorithm>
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
  } else if (!(crossing_weight >= 0.0 && crossing_weight < 1.0)) {
    err << "crossing_weight = " << crossing_weight << " is outside [0, 1)";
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
  computeClearance();
  ox_ = grid.info().origin_x;
  oy_ = grid.info().origin_y;
  cos_ = std::cos(grid.info().origin_yaw);
  sin_ = std::sin(grid.info().origin_yaw);
  inv_res_ = 1.0 / grid.resolution();
  width_ = w;
  height_ = h;
}

void WallMap::computeClearance() {
  // Two-pass chamfer transform with unit weights over the 8 neighbours: exact for the Chebyshev
  // distance. The border term makes the cells outside the grid walls.
  const int w = grid_.width(), h = grid_.height();
  std::vector<int> d(wall_.size());
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const std::size_t k = grid_.index(i, j);
      d[k] = wall_[k] ? 0 : std::min(std::min(i + 1, w - i), std::min(j + 1, h - j));
    }
  }
  auto relax = [&](int i, int j, int di, int dj) {
    const int ni = i + di, nj = j + dj;
    if (ni < 0 || nj < 0 || ni >= w || nj >= h) return;
    int& v = d[grid_.index(i, j)];
    v = std::min(v, d[grid_.index(ni, nj)] + 1);
  };
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      relax(i, j, -1, 0);
      relax(i, j, -1, -1);
      relax(i, j, 0, -1);
      relax(i, j, 1, -1);
    }
  }
  for (int j = h - 1; j >= 0; --j) {
    for (int i = w - 1; i >= 0; --i) {
      relax(i, j, 1, 0);
      relax(i, j, 1, 1);
      relax(i, j, 0, 1);
      relax(i, j, -1, 1);
    }
  }
  clearance_.resize(d.size());
  for (std::size_t k = 0; k < d.size(); ++k)
    clearance_[k] = static_cast<uint8_t>(std::min(d[k], 255));
}

bool WallMap::isFree(const Eigen::Vector2d& world) const {
  const Eigen::Vector2i c = grid_.cellOf(world);
  return !isWallCell(c.x(), c.y());
}

bool WallMap::traversalTouchesWall(const Eigen::Vector2d& ga, const Eigen::Vector2d& gb) const {
  // A cell inside the grid is a wall exactly when its clearance is 0 (one array for the shortcuts
  // and the traversal: fewer cache lines).
  const bool all_free = traverseSegment(ga, gb, [this](int i, int j) {
    return i >= 0 && j >= 0 && i < width_ && j < height_ &&
           clearance_[static_cast<std::size_t>(j) * width_ + static_cast<std::size_t>(i)] != 0;
  });
  return !all_free;
}

}  // namespace pdr_localization
