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
  } else if (!(unknown_depth_sigma >= 0.0) || !std::isfinite(unknown_depth_sigma)) {
    err << "unknown_depth_sigma = " << unknown_depth_sigma << " m is outside [0, inf)";
  } else if (unknown_depth_sigma > 0.0 && !unknown_is_wall) {
    err << "unknown_depth_sigma = " << unknown_depth_sigma
        << " m needs unknown_is_wall (unknown cells are then soft walls)";
  } else if (unknown_depth_sigma > 0.0 && inflation_radius > 0.0) {
    err << "unknown_depth_sigma = " << unknown_depth_sigma
        << " m cannot be combined with inflation_radius = " << inflation_radius << " m";
  }
  return err.str();
}

WallMap::WallMap(const OccupancyGrid& grid, const WallMapConfig& config)
    : grid_(grid), config_(config) {
  const std::string error = config.validate();
  if (!error.empty()) throw std::invalid_argument("WallMapConfig: " + error);
  const int w = grid.width(), h = grid.height();
  std::vector<uint8_t> raw(grid.data().size(), 0), soft;
  if (config.unknown_depth_sigma > 0.0) soft.assign(raw.size(), 0);
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const int v = grid.data()[k];
    const bool unknown = v < 0 || v > 100;
    raw[k] = unknown ? config.unknown_is_wall : v >= config.occupied_threshold;
    if (!soft.empty()) soft[k] = unknown;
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
  if (!soft.empty()) computeSoftDepth(soft);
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

void WallMap::computeSoftDepth(const std::vector<uint8_t>& soft) {
  // Distance to the nearest free cell by a two-pass chamfer transform with weights 3 (edge) and 4
  // (diagonal), in thirds of a cell (within 6 % of the Euclidean distance).
  const int w = grid_.width(), h = grid_.height();
  const int big = 1 << 28;
  std::vector<int> d(wall_.size());
  for (std::size_t k = 0; k < d.size(); ++k) d[k] = wall_[k] ? big : 0;
  auto relax = [&](int i, int j, int di, int dj, int cost) {
    const int ni = i + di, nj = j + dj;
    if (ni < 0 || nj < 0 || ni >= w || nj >= h) return;
    int& v = d[grid_.index(i, j)];
    v = std::min(v, d[grid_.index(ni, nj)] + cost);
  };
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      relax(i, j, -1, 0, 3);
      relax(i, j, -1, -1, 4);
      relax(i, j, 0, -1, 3);
      relax(i, j, 1, -1, 4);
    }
  }
  for (int j = h - 1; j >= 0; --j) {
    for (int i = w - 1; i >= 0; --i) {
      relax(i, j, 1, 0, 3);
      relax(i, j, 1, 1, 4);
      relax(i, j, 0, 1, 3);
      relax(i, j, -1, 1, 4);
    }
  }
  const double sigma = config_.unknown_depth_sigma, res = grid_.resolution();
  soft_factor_.assign(d.size(), 1.0f);
  soft_depth_.assign(d.size(), 0.0f);
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (!wall_[k]) continue;
    if (!soft[k]) {
      soft_factor_[k] = -1.0f;  // hard: crossing_weight (kept exact, not as a float)
      soft_depth_[k] = -1.0f;
      continue;
    }
    // No free cell anywhere: the whole grid is unknown; depth infinite.
    const double depth = d[k] >= big ? INFINITY : std::max(0.0, (d[k] / 3.0 - 0.5) * res);
    soft_depth_[k] = static_cast<float>(depth);
    soft_factor_[k] = static_cast<float>(std::exp(-0.5 * (depth / sigma) * (depth / sigma)));
  }
}

double WallMap::softDepth(int i, int j) const {
  if (!grid_.contains(i, j)) return -1.0;
  const std::size_t k = grid_.index(i, j);
  if (soft_depth_.empty()) return wall_[k] ? -1.0 : 0.0;
  return soft_depth_[k];
}

double WallMap::traversalFactor(const Eigen::Vector2d& ga, const Eigen::Vector2d& gb) const {
  // The least factor of the cells touched; a hard wall (or leaving the grid) with factor 0 ends it.
  double factor = 1.0;
  const bool finite = traverseSegment(ga, gb, [&](int i, int j) {
    const float f =
        i < 0 || j < 0 || i >= width_ || j >= height_
            ? -1.0f
            : soft_factor_[static_cast<std::size_t>(j) * width_ + static_cast<std::size_t>(i)];
    factor = std::min(factor, f < 0.0f ? config_.crossing_weight : static_cast<double>(f));
    return factor > 0.0;
  });
  (void)finite;  // a non-finite segment visits nothing: treated as a wall below
  if (!(std::isfinite(ga.x()) && std::isfinite(ga.y()) && std::isfinite(gb.x()) &&
        std::isfinite(gb.y())))
    return config_.crossing_weight;
  return factor;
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
