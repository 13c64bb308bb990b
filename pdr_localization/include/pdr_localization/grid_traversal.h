// Exact traversal of a segment over a unit grid (Amanatides & Woo 1987), in grid units.
//
// Rule: cells are closed squares [i, i+1] x [j, j+1], the segment is closed, and a cell is visited
// when the two intersect, even in a single point. Hence
// - a segment passing exactly through a cell corner visits all four cells around that corner (the
//   two it passes between and the two diagonal ones), so nothing slips diagonally between two wall
//   cells that touch at a corner;
// - an end point lying on a cell edge (corner) visits both (all four) cells sharing it;
// - a segment lying on a grid line visits the cells on both sides of it;
// - a degenerate segment (a == b) visits the 1, 2 or 4 cells containing the point.
// Crossings of a vertical and a horizontal grid line less than kCornerTolerance cells apart along
// the segment count as a corner crossing (conservative: floating-point rounding never opens a
// diagonal gap). Every cell is visited once, in order along the segment.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace pdr_localization {

constexpr double kCornerTolerance = 1e-9;  // [cells]

// Calls visit(i, j) for every cell the segment a-b (grid units) touches, in order from a; stops and
// returns false as soon as visit returns false. Returns true when every cell was visited.
// Non-finite input visits nothing and returns false.
template <typename Visit>
bool traverseSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Visit&& visit) {
  if (!a.allFinite() || !b.allFinite()) return false;
  const double du = b.x() - a.x();
  const double dv = b.y() - a.y();
  if (du == 0.0 || dv == 0.0) {
    // Axis-aligned or a point: a rectangle of cells.
    const double umin = std::fmin(a.x(), b.x()), umax = std::fmax(a.x(), b.x());
    const double vmin = std::fmin(a.y(), b.y()), vmax = std::fmax(a.y(), b.y());
    const int i0 = static_cast<int>(std::ceil(umin)) - 1, i1 = static_cast<int>(std::floor(umax));
    const int j0 = static_cast<int>(std::ceil(vmin)) - 1, j1 = static_cast<int>(std::floor(vmax));
    const int si = du < 0.0 ? -1 : 1, sj = dv < 0.0 ? -1 : 1;
    for (int j = sj > 0 ? j0 : j1; sj > 0 ? j <= j1 : j >= j0; j += sj) {
      for (int i = si > 0 ? i0 : i1; si > 0 ? i <= i1 : i >= i0; i += si) {
        if (!visit(i, j)) return false;
      }
    }
    return true;
  }
  const int sx = du > 0.0 ? 1 : -1;
  const int sy = dv > 0.0 ? 1 : -1;
  // The cell whose interior the segment enters right after t = 0.
  int i = sx > 0 ? static_cast<int>(std::floor(a.x())) : static_cast<int>(std::ceil(a.x())) - 1;
  int j = sy > 0 ? static_cast<int>(std::floor(a.y())) : static_cast<int>(std::ceil(a.y())) - 1;
  const bool on_u = std::floor(a.x()) == a.x();
  const bool on_v = std::floor(a.y()) == a.y();
  // Cells behind the start point that it touches when it lies on a grid line.
  if (on_u && on_v && !visit(i - sx, j - sy)) return false;
  if (on_u && !visit(i - sx, j)) return false;
  if (on_v && !visit(i, j - sy)) return false;
  if (!visit(i, j)) return false;
  const double length = std::hypot(du, dv);
  const double tie = kCornerTolerance / length;
  for (;;) {
    // Parameters of the next vertical and horizontal grid line crossings, computed afresh from the
    // start point (no accumulated rounding).
    const double tx = ((sx > 0 ? i + 1 : i) - a.x()) / du;
    const double ty = ((sy > 0 ? j + 1 : j) - a.y()) / dv;
    const double t = tx < ty ? tx : ty;  // finite here; inline unlike fmin
    if (t > 1.0) return true;
    if (std::fabs(tx - ty) <= tie) {  // through a corner: the two side cells, then the diagonal
      if (!visit(i + sx, j) || !visit(i, j + sy)) return false;
      i += sx;
      j += sy;
    } else if (tx < ty) {
      i += sx;
    } else {
      j += sy;
    }
    if (!visit(i, j)) return false;
  }
}

// All cells touched by the segment, in order.
inline std::vector<Eigen::Vector2i> segmentCells(const Eigen::Vector2d& a,
                                                 const Eigen::Vector2d& b) {
  std::vector<Eigen::Vector2i> cells;
  traverseSegment(a, b, [&cells](int i, int j) {
    cells.emplace_back(i, j);
    return true;
  });
  return cells;
}

}  // namespace pdr_localization
