// Which cells a walker cannot enter, and whether a step segment crosses one.
// World coordinates in metres (map frame).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "pdr_localization/occupancy_grid.h"

namespace pdr_localization {

struct WallMapConfig {
  int occupied_threshold = 50;  // a cell with value in [occupied_threshold, 100] is a wall; 1..100
  bool unknown_is_wall = true;  // cells with value -1 (or outside 0..100) are walls
  double inflation_radius = 0.0;  // [m] >= 0: cells whose centre is within this distance of a
                                  // wall cell's centre become walls too
  // [0, 1): likelihood factor of a step whose segment touches a wall (WallConstraint). 0 = walls
  // are impassable (the particle dies); above 0 the floor plan is trusted less than fully (a
  // shop front drawn as a line the walker may cross, an open door drawn closed).
  double crossing_weight = 0.0;
  // [m] >= 0. 0: unknown cells are walls or free as unknown_is_wall says. Above 0 (needs
  // unknown_is_wall, no inflation), unknown cells are *soft* walls: a step whose segment touches
  // some has the likelihood factor exp(-d^2 / (2 sigma^2)), d the greatest depth of the unknown
  // cells it touches (distance from the cell's centre to the nearest free cell's centre, less half
  // a cell). A thin line (a shop front drawn in grey, a label) costs little, walking deep into a
  // region costs much; occupied cells and the outside of the grid stay walls (crossing_weight).
  double unknown_depth_sigma = 0.0;
  // Empty when valid, else a message naming the field, its value and the allowed range.
  std::string validate() const;
};

class WallMap {
 public:
  // Throws std::invalid_argument when config.validate() fails.
  WallMap(const OccupancyGrid& grid, const WallMapConfig& config);

  const OccupancyGrid& grid() const { return grid_; }
  const WallMapConfig& config() const { return config_; }
  // Cells outside the grid are walls.
  bool isWallCell(int i, int j) const {
    return !grid_.contains(i, j) || wall_[grid_.index(i, j)] != 0;
  }
  bool isFree(const Eigen::Vector2d& world) const;
  // True when the closed segment a-b touches a wall cell (exact traversal, see grid_traversal.h).
  // Shortcuts with the same answer: a segment whose start (or start, middle and end) lie in cells
  // of enough clearance for its extent cannot reach a wall, so it is not traversed.
  // Inline (the particle filter's inner loop); the traversal itself is out of line.
  [[gnu::always_inline]] bool segmentCrossesWall(const Eigen::Vector2d& a,
                                                 const Eigen::Vector2d& b) const {
    const Eigen::Vector2d ga = toGrid(a), gb = toGrid(b);
    // Shortcuts with the traversal's answer. Every point p of the segment lies within g (infinity
    // norm, grid cells) of one of the sample points q_k chosen below, and a closed cell touched by
    // p lies within ceil(g) + 1 cells (Chebyshev) of q_k's cell; so when every q_k's cell has a
    // clearance >= ceil(g) + 2, no touched cell is a wall. Samples: the start alone (g = extent),
    // then start, middle and end (g = extent / 4).
    const double extent = (gb - ga).cwiseAbs().maxCoeff();
    if (extent < 250.0) {  // false for NaN: the traversal refuses those
      if (clearAt(ga, static_cast<int>(std::ceil(extent)) + 2)) return false;
      const int need = static_cast<int>(std::ceil(0.25 * extent)) + 2;
      if (clearAt(ga, need) && clearAt(gb, need) && clearAt(0.5 * (ga + gb), need)) return false;
    }
    return traversalTouchesWall(ga, gb);
  }
  // Likelihood factor of the step a-b: 1 when it touches no wall cell, else crossing_weight for a
  // (hard) wall, and with unknown_depth_sigma the least factor of the soft cells touched (see
  // WallMapConfig). Equals segmentCrossesWall ? crossing_weight : 1 without soft walls.
  [[gnu::always_inline]] double segmentFactor(const Eigen::Vector2d& a,
                                              const Eigen::Vector2d& b) const {
    if (soft_factor_.empty()) return segmentCrossesWall(a, b) ? config_.crossing_weight : 1.0;
    const Eigen::Vector2d ga = toGrid(a), gb = toGrid(b);
    const double extent = (gb - ga).cwiseAbs().maxCoeff();
    if (extent < 250.0) {
      if (clearAt(ga, static_cast<int>(std::ceil(extent)) + 2)) return 1.0;
      const int need = static_cast<int>(std::ceil(0.25 * extent)) + 2;
      if (clearAt(ga, need) && clearAt(gb, need) && clearAt(0.5 * (ga + gb), need)) return 1.0;
    }
    return traversalFactor(ga, gb);
  }
  // Depth [m] of a soft (unknown) cell into its region, as the factor uses it; 0 for a free cell,
  // -1 for a hard wall or a cell outside the grid. Only with unknown_depth_sigma > 0 (else -1 for
  // every wall cell).
  double softDepth(int i, int j) const;
  // Chebyshev distance [cells] from cell (i, j) to the nearest wall cell, cells outside the grid
  // counting as walls (0 on a wall; saturates at 255). Precomputed, one byte a cell (cache).
  int clearance(int i, int j) const {
    return grid_.contains(i, j) ? clearance_[grid_.index(i, j)] : 0;
  }
  // Free cells (i, j), for sampling uniformly over free space.
  const std::vector<Eigen::Vector2i>& freeCells() const { return free_cells_; }
  std::size_t wallCellCount() const { return wall_count_; }

 private:
  OccupancyGrid grid_;
  WallMapConfig config_;
  void computeClearance();
  // World -> grid with the inverse resolution precomputed (the step test's hot path).
  Eigen::Vector2d toGrid(const Eigen::Vector2d& w) const {
    const double dx = w.x() - ox_, dy = w.y() - oy_;
    return Eigen::Vector2d((cos_ * dx + sin_ * dy) * inv_res_, (-sin_ * dx + cos_ * dy) * inv_res_);
  }
  double ox_ = 0.0, oy_ = 0.0, cos_ = 1.0, sin_ = 0.0, inv_res_ = 1.0;
  // Whether grid point q (grid units) lies in a cell of clearance >= need.
  [[gnu::always_inline]] bool clearAt(const Eigen::Vector2d& q, int need) const {
    if (!(q.x() >= 0.0 && q.y() >= 0.0 && q.x() < width_ && q.y() < height_)) return false;
    const int i = static_cast<int>(q.x()), j = static_cast<int>(q.y());
    return clearance_[static_cast<std::size_t>(j) * width_ + static_cast<std::size_t>(i)] >= need;
  }
  // The exact traversal of grid segment ga-gb: true when a touched cell is a wall.
  bool traversalTouchesWall(const Eigen::Vector2d& ga, const Eigen::Vector2d& gb) const;
  double traversalFactor(const Eigen::Vector2d& ga, const Eigen::Vector2d& gb) const;
  void computeSoftDepth(const std::vector<uint8_t>& soft);
  int width_ = 0, height_ = 0;

  std::vector<uint8_t> wall_;
  std::vector<uint8_t> clearance_;
  // With soft walls: per cell, the factor of touching it (1 free, -1 hard: crossing_weight, the
  // depth factor soft) and the soft depth [m] (-1 hard).
  std::vector<float> soft_factor_;
  std::vector<float> soft_depth_;
  std::vector<Eigen::Vector2i> free_cells_;
  std::size_t wall_count_ = 0;
};

}  // namespace pdr_localization
